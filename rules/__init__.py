"""Rule base: the answer-set programs (``*.lp``) and the loader that validates and assembles them."""
