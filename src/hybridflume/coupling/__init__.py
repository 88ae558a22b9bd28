"""Wave kinematics from another model (a wave-model export, SWASH output) for the SPH zone."""
