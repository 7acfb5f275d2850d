<?xml version="1.0" encoding="UTF-8"?>
<edges>
  <edge id="NC" from="N" to="C" numLanes="2" speed="36.11112" width="3.2" sidewalkWidth="2" />
  <edge id="CN" from="C" to="N" numLanes="2" speed="36.11112" width="3.2" sidewalkWidth="2" />
  <edge id="EC" from="E" to="C" numLanes="2" speed="36.11112" width="3.2" sidewalkWidth="2" />
  <edge id="CE" from="C" to="E" numLanes="2" speed="36.11112" width="3.2" sidewalkWidth="2" />
  <edge id="SC" from="S" to="C" numLanes="2" speed="36.11112" width="3.2" sidewalkWidth="2" />
  <edge id="CS" from="C" to="S" numLanes="2" speed="36.11112" width="3.2" sidewalkWidth="2" />
  <edge id="WC" from="W" to="C" numLanes="2" speed="36.11112" width="3.2" sidewalkWidth="2" />
  <edge id="CW" from="C" to="W" numLanes="2" speed="36.11112" width="3.2" sidewalkWidth="2" />
</edges>
