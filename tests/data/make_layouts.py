"""Write the two larger layout fixtures: ``lif-hall.json`` (VDA LIF 1.0.0) and ``opentcs-hall.xml``.

Both start from :func:`robotraffic.generators.hall_document` (a grid of aisles, docks on
spurs) and are written here with plain ``json`` and string formatting after the
specifications (LIF 1.0.0 section 8; openTCS ``model-7.0.0.xsd``), not with robotraffic's
own exporter, so the import tests read files the exporter did not make.

- ``lif-hall.json``: a 16 x 18 hall (288 crossings, 8 docks, 296 nodes). Rows are one-way
  aisles, eastbound on even rows and westbound on odd rows (one edge each, maxSpeed 0.8);
  columns and spurs are two-way (an edge per direction; columns maxSpeed 1.2, spurs none).
  A second vehicle type ``acme.forklift`` may use only the columns and spurs, so the file
  needs ``--vehicle-type``.
- ``opentcs-hall.xml``: a 15 x 20 hall (300 crossings, 10 docks, 310 points), coordinates in
  mm. Row aisles are one path each, drivable both ways (maxVelocity 1000 and
  maxReverseVelocity 700 mm/s), columns two opposing paths (900 mm/s each), spurs one path
  both ways at 500 mm/s; the corner crossings are PARK_POSITIONs; the path between
  ``r7c9`` and ``r7c10`` is locked; one location per dock, linked to the dock's point.

Run ``python tests/data/make_layouts.py`` to regenerate; tests/test_interchange_large.py
checks that the committed files are what this script writes.
"""

from __future__ import annotations

import json
from pathlib import Path

from robotraffic.generators import grid_node_id, hall_document

HERE = Path(__file__).resolve().parent

LIF_HALL = {"rows": 16, "cols": 18, "spur_docks": 8, "spacing": 5.0}
OPENTCS_HALL = {"rows": 15, "cols": 20, "spur_docks": 10, "spacing": 5.0}
LOCKED = ("r7c9", "r7c10")


def _is_row(a: str, b: str) -> bool:
    """Both ends are crossings of the same grid row."""
    return a.startswith("r") and b.startswith("r") and a.split("c")[0] == b.split("c")[0]


def _is_spur(a: str, b: str) -> bool:
    return a.startswith("dock") or b.startswith("dock")


def lif_hall() -> str:
    """The text of ``lif-hall.json``."""
    doc = hall_document(LIF_HALL["rows"], LIF_HALL["cols"], spacing=LIF_HALL["spacing"],
                        spur_docks=LIF_HALL["spur_docks"])
    tug, fork = "acme.tugger", "acme.forklift"
    nodes = [{"nodeId": n["id"], "mapId": "hall", "nodePosition": {"x": n["x"], "y": n["y"]},
              "vehicleTypeNodeProperties": [{"vehicleTypeId": tug}, {"vehicleTypeId": fork}]}
             for n in doc["network"]["nodes"]]
    edges = []

    def edge(a: str, b: str, speed: float | None, types: list[str]) -> None:
        props = []
        for t in types:
            p = {"vehicleTypeId": t, "rotationAllowed": False}
            if speed is not None:
                p["maxSpeed"] = speed
            props.append(p)
        edges.append({"edgeId": f"{a}-{b}", "startNodeId": a, "endNodeId": b, "vehicleTypeEdgeProperties": props})

    for e in doc["network"]["edges"]:
        a, b = e["from"], e["to"]
        if _is_row(a, b):
            row = int(a[1:].split("c")[0])
            edge(a, b, 0.8, [tug]) if row % 2 == 0 else edge(b, a, 0.8, [tug])
        else:
            speed = None if _is_spur(a, b) else 1.2
            edge(a, b, speed, [tug, fork])
            edge(b, a, speed, [tug, fork])
    stations = [{"stationId": f"station-{n['id']}", "interactionNodeIds": [n["id"]], "stationName": n["id"]}
                for n in doc["network"]["nodes"] if n.get("kind") == "dock"]
    lif = {
        "metaInformation": {"projectIdentification": "robotraffic hall fixture", "creator": "tests/data/make_layouts.py",
                            "exportTimestamp": "2024-03-01T10:00:00.00Z", "lifVersion": "1.0.0"},
        "layouts": [{"layoutId": "hall", "layoutName": "Hall 16 x 18", "layoutVersion": "1",
                     "nodes": nodes, "edges": edges, "stations": stations}],
    }
    return json.dumps(lif, indent=1) + "\n"


def opentcs_hall() -> str:
    """The text of ``opentcs-hall.xml``."""
    rows, cols = OPENTCS_HALL["rows"], OPENTCS_HALL["cols"]
    doc = hall_document(rows, cols, spacing=OPENTCS_HALL["spacing"], spur_docks=OPENTCS_HALL["spur_docks"])
    corners = {grid_node_id(0, 0), grid_node_id(0, cols - 1), grid_node_id(rows - 1, 0),
               grid_node_id(rows - 1, cols - 1)}
    pos = {n["id"]: (round(n["x"] * 1000), round(n["y"] * 1000)) for n in doc["network"]["nodes"]}
    lines = ['<?xml version="1.0" encoding="UTF-8" standalone="yes"?>',
             '<model version="7.0.0" name="robotraffic-hall-fixture">']
    for n in doc["network"]["nodes"]:
        x, y = pos[n["id"]]
        kind = "PARK_POSITION" if n["id"] in corners else "HALT_POSITION"
        lines += [f'    <point name="{n["id"]}" positionX="{x}" positionY="{y}" positionZ="0" '
                  f'vehicleOrientationAngle="NaN" type="{kind}">',
                  '        <maxVehicleBoundingBox length="1000" width="1000" height="1000" referenceOffsetX="0" '
                  'referenceOffsetY="0"/>',
                  '        <pointLayout labelOffsetX="-10" labelOffsetY="-20" layerId="0"/>',
                  '    </point>']

    def path(a: str, b: str, fwd: int, rev: int, locked: bool = False) -> None:
        (xa, ya), (xb, yb) = pos[a], pos[b]
        length = round(((xa - xb) ** 2 + (ya - yb) ** 2) ** 0.5)
        lines.extend([f'    <path name="{a} --- {b}" sourcePoint="{a}" destinationPoint="{b}" length="{length}" '
                      f'maxVelocity="{fwd}" maxReverseVelocity="{rev}" locked="{str(locked).lower()}">',
                      '        <pathLayout connectionType="DIRECT" layerId="0"/>',
                      '    </path>'])

    for e in doc["network"]["edges"]:
        a, b = e["from"], e["to"]
        if _is_spur(a, b):
            path(a, b, 500, 500)
        elif _is_row(a, b):
            path(a, b, 1000, 700, locked=(a, b) == LOCKED)
        else:
            path(a, b, 900, 0)
            path(b, a, 900, 0)
    lines += ['    <locationType name="Transfer station">',
              '        <allowedOperation name="Load cargo"/>',
              '        <locationTypeLayout locationRepresentation="LOAD_TRANSFER_GENERIC"/>',
              '    </locationType>']
    for n in doc["network"]["nodes"]:
        if n.get("kind") == "dock":
            x, y = pos[n["id"]]
            lines += [f'    <location name="Station {n["id"]}" positionX="{x}" positionY="{y - 1000}" positionZ="0" '
                      'type="Transfer station" locked="false">',
                      f'        <link point="{n["id"]}"/>',
                      '        <locationLayout labelOffsetX="-10" labelOffsetY="-20" locationRepresentation="DEFAULT" '
                      'layerId="0"/>',
                      '    </location>']
    lines += ['    <visualLayout name="VLayout-01" scaleX="50.0" scaleY="50.0">',
              '        <layer id="0" ordinal="0" visible="true" name="Layer-01" groupId="0"/>',
              '        <layerGroup id="0" name="Default layer group" visible="true"/>',
              '    </visualLayout>',
              '</model>']
    return "\n".join(lines) + "\n"


FILES = {"lif-hall.json": lif_hall, "opentcs-hall.xml": opentcs_hall}


if __name__ == "__main__":
    for fname, make in FILES.items():
        (HERE / fname).write_text(make(), encoding="utf-8")
        print(f"wrote {HERE / fname}")
