scenes: [medium]
---
scenes: [easy]
