# expect: :3:17: sensing.angle_filter: must be one of none, lowpass, kalman (got 'median')
sensing:
  angle_filter: median
