axes: {sede: [1, 2]}
