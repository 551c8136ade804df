joints: [1, 2]
