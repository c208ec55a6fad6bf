# expect: :3:10: leg.links: expected a list
leg:
  links: {name: thigh}
