scenario: reference
batch_size: 1
axes:
  motor: pmsm_8p4kw, pmsm_8p4kw_losses
