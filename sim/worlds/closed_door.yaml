# The default house with the bedroom door closed.
base: default
doors:
  - {id: bedroom, open: false}
