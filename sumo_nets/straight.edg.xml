<?xml version="1.0" encoding="UTF-8"?>
<edges>
  <edge id="WM" from="W" to="M" numLanes="1" speed="36.11112" width="3.2" sidewalkWidth="2" />
  <edge id="MW" from="M" to="W" numLanes="1" speed="36.11112" width="3.2" sidewalkWidth="2" />
  <edge id="ME" from="M" to="E" numLanes="1" speed="36.11112" width="3.2" sidewalkWidth="2" />
  <edge id="EM" from="E" to="M" numLanes="1" speed="36.11112" width="3.2" sidewalkWidth="2" />
</edges>
