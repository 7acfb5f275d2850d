<?xml version="1.0" encoding="UTF-8"?>
<nodes>
  <node id="W" x="-300" y="0" type="priority" />
  <node id="M" x="0" y="0" type="priority" />
  <node id="E" x="200" y="0" type="priority" />
</nodes>
