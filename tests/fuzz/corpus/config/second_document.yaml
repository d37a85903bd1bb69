grasp: {friction: 0.3}
---
grasp: {friction: 0.9}
