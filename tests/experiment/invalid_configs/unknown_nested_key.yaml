# expect: :5:7: leg.links[0].weight: unknown key
leg:
  links:
    - name: thigh
      weight: 12.3
      length: 0.4
