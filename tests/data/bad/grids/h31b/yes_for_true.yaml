scenes: [medium]
settings: {navigation: yes}
