scenes: [medium]
description: ÿþ
