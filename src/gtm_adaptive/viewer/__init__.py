"""Live viewing and replay of flights in Rerun (``rerun-sdk``), with a fixed blueprint."""

from __future__ import annotations

from gtm_adaptive.viewer.rerun_sink import (
    ANALYTICS_OPT_IN_ENV,
    DEFAULT_ADDRESS,
    RerunSink,
    ViewerError,
    ensure_analytics_off,
    log_recording,
    rerun_executable,
)

__all__ = ["ANALYTICS_OPT_IN_ENV", "DEFAULT_ADDRESS", "RerunSink", "ViewerError", "ensure_analytics_off",
           "log_recording", "rerun_executable"]
