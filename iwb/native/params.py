"""Route-file params of the ``iwb`` and ``iwb-ssm`` devices (docs/native.md section 2).

SUMO keeps ``<param key="has.iwb.device" .../>`` and ``device.iwb.*`` params of a vehicle
or vType, but TraCI cannot read them back: ``getParameter`` answers ``has.<name>.device``
with SUMO's own device status ("false" for a device SUMO does not know) and refuses
``device.<name>.*`` keys for a device it does not have (measured with SUMO 1.28). So they
are read here from the route and additional files SUMO loaded
(``simulation.getOption("route-files")``, absolute paths), once at the start. A file is
parsed only if its bytes mention ``iwb`` (SUMO's Braunschweig trips, 20 MB, cost nothing).
"""

from __future__ import annotations

import gzip
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

from iwb.native.options import OptionError, parse_bool

VEHICLE_TAGS = ("vehicle", "trip", "flow")
KEYS_PREFIX = ("has.iwb.device", "has.iwb-ssm.device", "device.iwb.", "device.iwb-ssm.")


@dataclass
class RouteParams:
    """The iwb params of vehicles, flows and vTypes, by id."""

    vehicles: dict[str, dict[str, str]] = field(default_factory=dict)
    flows: dict[str, dict[str, str]] = field(default_factory=dict)
    vtypes: dict[str, dict[str, str]] = field(default_factory=dict)

    def get(self, vehicle_id: str, vtype: str, key: str) -> str | None:
        """``key`` of the vehicle, else of its flow (SUMO names flow vehicles
        ``<flow>.<n>``), else of its vType; None if none has it."""
        own = self.vehicles.get(vehicle_id)
        if own is not None and key in own:
            return own[key]
        flow_id = vehicle_id.rpartition(".")[0]
        flow = self.flows.get(flow_id) if flow_id else None
        if flow is not None and key in flow:
            return flow[key]
        return self.vtypes.get(vtype, {}).get(key)

    def flag(self, vehicle_id: str, vtype: str, device: str) -> bool | None:
        """``has.<device>.device`` of the vehicle (None: not given)."""
        text = self.get(vehicle_id, vtype, f"has.{device}.device")
        if text is None:
            return None
        try:
            return parse_bool(f"has.{device}.device", text)
        except OptionError:
            raise OptionError(
                f"vehicle '{vehicle_id}': param has.{device}.device={text!r} is not a boolean"
            ) from None

    def mentions(self, key: str) -> bool:
        """Whether any vehicle, flow or vType has ``key``."""
        return any(key in d for t in (self.vehicles, self.flows, self.vtypes) for d in t.values())


def _read_bytes(path: Path) -> bytes:
    data = path.read_bytes()
    return gzip.decompress(data) if data[:2] == b"\x1f\x8b" else data


def read_params(files: Iterable[Path]) -> RouteParams:
    """The iwb params in ``files`` (route or additional files); OptionError naming a file
    that is missing or not well-formed."""
    out = RouteParams()
    for path in files:
        try:
            data = _read_bytes(path)
        except OSError as exc:
            raise OptionError(f"cannot read {path}: {exc.strerror}") from None
        if b"iwb" not in data:
            continue
        try:
            root = ET.fromstring(data)
        except ET.ParseError as exc:
            raise OptionError(f"{path}: not well-formed XML ({exc})") from None
        for el in root.iter():
            if el.tag not in (*VEHICLE_TAGS, "vType"):
                continue
            found = {
                p.get("key", ""): p.get("value", "")
                for p in el.findall("param")
                if p.get("key", "").startswith(KEYS_PREFIX)
            }
            if not found:
                continue
            ident = el.get("id", "")
            table = (
                out.vtypes if el.tag == "vType" else out.flows if el.tag == "flow" else out.vehicles
            )
            table.setdefault(ident, {}).update(found)
    return out


def loaded_files(option_text: str) -> list[Path]:
    """The files of a SUMO file-list option value (comma-separated)."""
    return [Path(p.strip()) for p in option_text.split(",") if p.strip()]
