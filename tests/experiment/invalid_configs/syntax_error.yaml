# expect: YAML syntax error
leg:
  links: [ {name: thigh
