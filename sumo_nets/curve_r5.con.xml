<?xml version="1.0" encoding="UTF-8"?>
<connections>
  <crossing node="X" edges="XB BX" priority="true" width="4" shape="-2.94449,-6.7 -8.48705,-9.9" />
  <connection from="AX" to="XB" fromLane="1" toLane="1" shape="-4.33714,-7.48782 -4.36243,-7.44319 -4.38727,-7.3983" />
</connections>
