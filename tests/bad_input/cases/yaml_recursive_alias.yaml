# A recursive alias: must be a clear error, not a stack overflow.
loop: &a [*a]
dimension: 2
spacing: 0.01
time: {end: 0.003}
