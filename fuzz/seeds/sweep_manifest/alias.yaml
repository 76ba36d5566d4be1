name: &n aliased
scenarios: &s ["worlds/a.yaml"]
seeds: &k [1, 2]
parameters: {nav.max_vel_x: *k}
