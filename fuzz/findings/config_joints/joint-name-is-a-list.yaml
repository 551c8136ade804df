joints: {[a]: 1}
