# expect: :3:12: leg.gravity: must be >= 0 (got .inf)
leg:
  gravity: .inf
