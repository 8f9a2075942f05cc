# The scene is a list, not a mapping of keys.
- dimension: 2
- spacing: 0.01
