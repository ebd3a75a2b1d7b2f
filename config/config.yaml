# The embedded default campaign: the thesis problem on a coarse mesh with a small budget, so
# that `make run` finishes in minutes on a 2-core machine. Every key left out takes the
# schema's default (the thesis value); see workflow/schemas/*.schema.yaml.
campaign: default
