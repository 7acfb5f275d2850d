<?xml version="1.0" encoding="UTF-8"?>
<nodes>
  <node id="A" x="0" y="1.6" type="priority" />
  <node id="X" x="-10.04589" y="-15.8" type="priority" />
</nodes>
