stages:
  contacts: {plugin: force_closure, with: {spacing: 0.0001}}
object: {prism: {height: 0.1, polygon: [[1e6, 0], [0, 1e6], [-1e6, 0], [0, -1e6]]}}
