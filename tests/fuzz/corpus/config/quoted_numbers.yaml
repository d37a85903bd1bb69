grasp: {friction: '0.5', f_max: !!str 5}
