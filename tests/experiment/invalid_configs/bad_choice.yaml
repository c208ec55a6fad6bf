# expect: :3:17: model.gravity_form: must be one of paper_eq20, energy_gradient (got 'newton')
model:
  gravity_form: newton
