<?xml version="1.0" encoding="UTF-8"?>
<!-- corridor-crossing.xml with a person to follow, for `norm experiment`:
     norm's own attribute followed="true" marks the person the robot (type 2)
     follows, along the agent's waypoints at `speed` m/s, waiting while the
     robot is over `wait_for_robot` m behind. pedsim_ros ignores the
     attribute; `norm sim` and `norm experiment` read it.
       norm experiment examples/pedsim/corridor-follow.xml -->
<scenario>
  <obstacle x1="0" y1="0" x2="30" y2="0"/>
  <obstacle x1="0" y1="6" x2="13" y2="6"/>
  <obstacle x1="17" y1="6" x2="30" y2="6"/>
  <obstacle x1="13" y1="6" x2="13" y2="16"/>
  <obstacle x1="17" y1="6" x2="17" y2="16"/>
  <waypoint id="west" x="2" y="3" r="1"/>
  <waypoint id="middle" x="15" y="3" r="1"/>
  <waypoint id="east" x="28" y="3" r="1"/>
  <waypoint id="north" x="15" y="14" r="1"/>
  <queue id="desk" x="25" y="1.2" direction="180"/>
  <agent x="4" y="3" n="6" dx="3" dy="3" type="0">
    <addwaypoint id="east"/>
    <addwaypoint id="west"/>
  </agent>
  <agent x="26" y="3" n="6" dx="3" dy="3" type="0">
    <addwaypoint id="west"/>
    <addwaypoint id="north"/>
    <addwaypoint id="east"/>
  </agent>
  <!-- the followed person: along the corridor, then north into the side corridor -->
  <agent x="3" y="3" n="1" type="0" followed="true" speed="0.8" wait_for_robot="6">
    <addwaypoint id="middle"/>
    <addwaypoint id="north"/>
  </agent>
  <agent x="1" y="3" n="1" dx="0" dy="0" type="2"/>
</scenario>
