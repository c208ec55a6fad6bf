# expect: :7:17: leg.links[0].mass: must be > 0 (got -12.3)
leg:
  gravity: 9.81
  links:
    - name: thigh
      length: 0.42672
      mass:     -12.3
      radius: 0.06
    - {name: shank, length: 0.41402, mass: 4.95, radius: 0.0476}
