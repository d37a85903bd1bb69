object: {mass: 0.2}
