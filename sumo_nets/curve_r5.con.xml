<?xml version="1.0" encoding="UTF-8"?>
<connections>
  <crossing node="X" edges="C2 -C2" priority="true" width="4" shape="-2.94449,-6.7 -8.48705,-9.9" />
  <connection from="C1" to="C2" fromLane="1" toLane="1" shape="-4.33714,-7.48782 -4.36243,-7.44319 -4.38727,-7.3983" />
  <connection from="C2" to="C1" fromLane="1" toLane="1" shape="0.01403,-0.00002 0.06524,-0.00043 0.11643,-0.00136" />
</connections>
