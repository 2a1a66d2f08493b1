# The default house with the bedroom door closed.
base: default
description: the default house with the bedroom door closed
doors:
  - {id: bedroom, open: false}
