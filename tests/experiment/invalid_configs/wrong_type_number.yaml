# expect: :3:12: leg.gravity: expected a number, got 'strong'
leg:
  gravity: strong
