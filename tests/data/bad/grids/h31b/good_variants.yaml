# a grid
title: Mine
axes: {scene: [easy, medium], seed: [1]}
settings: {frames: 4096}
variants: [{}, {navigation: true}]
