#!/bin/sh
# SPDX-License-Identifier: MIT
# Writes grid.net.xml: a 5 x 5 city grid of 200 m blocks, two lanes each
# way at 50 km/h, traffic lights at the inner junctions. Run under
# libfaketime's frozen clock so that netgenerate's date stays fixed;
# the output is committed so the scenario needs nothing but SUMO.
set -eu
cd "$(dirname "$0")"
FAKETIME="1970-01-01 00:00:00" LD_PRELOAD="$(ls /usr/lib/*/faketime/libfaketime.so.1)" TZ=UTC \
netgenerate --grid --grid.number 5 --grid.length 200 \
    --default.lanenumber 2 --default.speed 13.89 \
    --default-junction-type traffic_light --no-turnarounds true \
    --output-file grid.net.xml
