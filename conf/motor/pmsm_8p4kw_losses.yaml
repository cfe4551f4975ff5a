# The same motor with a loss model instead of a constant efficiency.
defaults:
  - pmsm_8p4kw
  - _self_
name: pmsm_8p4kw_losses
loss_model: rated_point
