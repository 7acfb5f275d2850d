<?xml version="1.0" encoding="UTF-8"?>
<connections>
  <crossing node="M" edges="ME EM" priority="true" width="4" />
</connections>
