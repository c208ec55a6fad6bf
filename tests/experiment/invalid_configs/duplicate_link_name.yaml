# expect: :5:14: leg.links[1].name: link name 'thigh' is used twice
leg:
  links:
    - {name: thigh, length: 0.4, mass: 12, radius: 0.06}
    - {name: thigh, length: 0.4, mass: 5, radius: 0.05}
