"""SUMO-native face of iwb (docs/native.md): ``iwb-sumo`` runs any ``.sumocfg`` with IWB as a
SUMO-style device (``--device.iwb.*`` options, ``has.iwb.device`` route-file params), writes
SUMO's output formats (the pedestrian SSM as ``SSMLog``, contacts as ``collisions``, one
``iwbinfo`` per equipped vehicle; ``.xml``, ``.csv`` or ``.parquet`` by file extension) and shows
each equipped vehicle's state as vehicle parameters and sumo-gui drawings.

Nothing here determines a study's results: the model (``iwb.core``, ``iwb.sumo``) is used as it
is, so the committed results stay keyed as they are (docs/README.md "Layout").
"""
