# expect: :4:3: leg.gravity: duplicate key
leg:
  gravity: 9.81
  gravity: 9.8
