"""Rows of flight data to the bytes of JSON messages, by the number rules of
:mod:`gtm_adaptive.flightlog.format`.

Messages are built per batch: the rows of a batch are turned to JSON numbers in one call
(``orjson`` when it is installed, else a precomputed ``%``-format template with ``repr``), then
slotted into a per-channel template. Both give the same values back.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping, Sequence

import numpy as np

from gtm_adaptive.flightdata import STEP_CHANNELS, TUNER_FIELDS, ChannelSpec
from gtm_adaptive.flightlog.format import json_bytes

try:  # optional accelerator: formats a whole batch of doubles in C
    import orjson
except ImportError:  # pragma: no cover - exercised by forcing the fallback in the tests
    orjson = None


class RowEncoder:
    """Turns rows ``(t_s, *fields)`` of one channel into JSON messages, a batch at a time.

    Parameters
    ----------
    fields : sequence of str
        Field names after ``t_s``.
    use_orjson : bool, optional
        Format the numbers with ``orjson`` (default: when it is installed).
    """

    def __init__(self, fields: Sequence[str], *, use_orjson: bool | None = None) -> None:
        names = ("t_s", *fields)
        self.width = len(names)
        self.use_orjson = (orjson is not None) if use_orjson is None else use_orjson
        if self.use_orjson and orjson is None:
            raise RuntimeError("orjson is not installed")
        body = ",".join(f'"{name}":%s' for name in names)
        self._template_s = "{" + body + "}"
        self._template_b = self._template_s.encode()
        self.template = self._template_b  # one message, a ``%s`` per number
        self._template_r = self._template_s.replace("%s", "%r")
        self._batch_templates: dict[int, bytes] = {}

    def encode(self, block: np.ndarray) -> list[bytes]:
        """JSON messages of the rows of ``block`` (shape ``(n, width)``, float64)."""
        if block.shape[0] == 0:
            return []
        if self.use_orjson:
            raw = orjson.dumps(np.ascontiguousarray(block, dtype=np.float64),
                               option=orjson.OPT_SERIALIZE_NUMPY)
            # every number of the batch into one template of n messages, split at the newlines
            # (JSON numbers and the field names hold none)
            n = block.shape[0]
            template = self._batch_templates.get(n)
            if template is None:
                template = self._batch_templates[n] = b"\n".join([self._template_b] * n)
            return (template % tuple(raw[2:-2].replace(b"],[", b",").split(b","))).split(b"\n")
        finite = np.isfinite(block).all(axis=1).tolist()
        out = []
        tr, ts = self._template_r, self._template_s
        for ok, row in zip(finite, block.tolist()):
            if ok:
                out.append((tr % tuple(row)).encode())
            else:
                out.append((ts % tuple(repr(v) if math.isfinite(v) else "null"
                                       for v in row)).encode())
        return out


class StepEncoder:
    """The messages of the step channels (:data:`~gtm_adaptive.flightdata.STEP_CHANNELS`, or
    a flight's own).

    Parameters
    ----------
    use_orjson : bool, optional
        As for :class:`RowEncoder`.
    channels : sequence of ChannelSpec, optional
        The channels, in message order (default :data:`~gtm_adaptive.flightdata.STEP_CHANNELS`).

    Notes
    -----
    With ``orjson`` every number of a batch, all channels together, is formatted in one call
    and slotted into one template of the whole batch.
    """

    def __init__(self, *, use_orjson: bool | None = None,
                 channels: Sequence[ChannelSpec] = STEP_CHANNELS) -> None:
        self.encoders = [RowEncoder(spec.fields, use_orjson=use_orjson) for spec in channels]
        self.topics = [spec.topic for spec in channels]
        self._template = (b"\n".join(enc.template for enc in self.encoders)
                          if all(enc.use_orjson for enc in self.encoders) else None)
        self._batch_templates: dict[int, bytes] = {}

    def encode(self, t: np.ndarray, arrays: Mapping[str, np.ndarray], start: int,
               stop: int) -> list[bytes]:
        """The step messages of rows ``[start, stop)`` of ``t`` and ``arrays`` (per topic),
        row after row, in channel order."""
        tcol = t[start:stop, None]
        if self._template is not None:
            block = np.concatenate([x for topic in self.topics
                                    for x in (tcol, arrays[topic][start:stop])], axis=1)
            raw = orjson.dumps(block.ravel(), option=orjson.OPT_SERIALIZE_NUMPY)
            m = stop - start
            template = self._batch_templates.get(m)
            if template is None:
                template = self._batch_templates[m] = b"\n".join([self._template] * m)
            return (template % tuple(raw[1:-1].split(b","))).split(b"\n")
        per_channel = [enc.encode(np.concatenate((tcol, arrays[topic][start:stop]), axis=1))
                       for enc, topic in zip(self.encoders, self.topics)]
        return list(itertools.chain.from_iterable(zip(*per_channel)))


def window_message(encoder: RowEncoder, t_s: float, record: Mapping[str, float]) -> bytes:
    """The message of one tuner window (fields :data:`~gtm_adaptive.flightdata.TUNER_FIELDS`)."""
    row = np.array([[t_s, *(float(record[f]) for f in TUNER_FIELDS)]], dtype=np.float64)
    return encoder.encode(row)[0]


def event_message(t_s: float, kind: str, detail: Mapping[str, object]) -> bytes:
    """The message of one flight event."""
    return json_bytes({"t_s": float(t_s), "kind": kind, "detail": dict(detail)})
