"""The flight-control computer: reference model, PI, dynamic inversion, MRAC and the BLSA tuner."""
