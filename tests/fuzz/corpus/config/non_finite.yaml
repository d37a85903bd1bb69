fingertip: {stiffness: .inf}
grasp: {f_max: .inf, contact_height: .nan}
object: {mass: .inf, prism: {height: .inf, polygon: [[0, 0], [1, 0], [0, .inf]]}}
