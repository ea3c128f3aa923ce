"""gtm-adaptive: metrics-driven adaptive control of a damaged GTM-like twin-jet in JSBSim.

Data flow of a flight (one module per block)::

    plant (JSBSim)  ->  sensors  ->  FCC: reference model, PI, dynamic inversion, MRAC, BLSA tuner
         ^                                                        |
         +---------------------- transport delay <----------------+

with logging (MCAP) and viewing (Rerun) on the side.
"""

__version__ = "0.1.0"
