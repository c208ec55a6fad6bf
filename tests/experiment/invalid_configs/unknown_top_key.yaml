# expect: :3:1: leggs: unknown key
# A typo at the top level.
leggs:
  gravity: 9.81
