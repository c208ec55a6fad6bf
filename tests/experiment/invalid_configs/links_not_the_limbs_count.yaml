# expect: :4:5: leg.links: the right_leg has 2 links (thigh and shank); 1 were given
leg:
  links:
    - {name: thigh, length: 0.4, mass: 12, radius: 0.06}
