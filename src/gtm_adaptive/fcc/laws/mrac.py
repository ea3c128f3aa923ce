"""Model reference adaptive control, the seed paper's law (eqs 7, 10)::

    u_ad = W' beta,    W_dot = -Gamma beta e' P b

It has no keys of its own: its gain ``Gamma`` and basis are the shared ``[adaptation]`` keys.
"""

from __future__ import annotations

NAME = "mrac"
TITLE = "MRAC (the paper's eq 10)"
PARAMETERS: tuple = ()
