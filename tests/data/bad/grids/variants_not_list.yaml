scenes: [medium]
variants: {navigation: true}
