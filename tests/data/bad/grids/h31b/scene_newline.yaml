scenes: ["med\nium"]
