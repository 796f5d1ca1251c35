<?xml version="1.0" encoding="UTF-8"?>
<!-- A pedsim_ros-style scenario: a corridor with a crossing, people walking
     both ways, a queue at an information desk, and the robot (type 2).
     `norm sim examples/pedsim/corridor-crossing.xml` runs it. -->
<scenario>
  <!-- walls -->
  <obstacle x1="0" y1="0" x2="30" y2="0"/>
  <obstacle x1="0" y1="6" x2="13" y2="6"/>
  <obstacle x1="17" y1="6" x2="30" y2="6"/>
  <obstacle x1="13" y1="6" x2="13" y2="16"/>
  <obstacle x1="17" y1="6" x2="17" y2="16"/>
  <!-- waypoints: id, position, radius -->
  <waypoint id="west" x="2" y="3" r="1"/>
  <waypoint id="east" x="28" y="3" r="1"/>
  <waypoint id="north" x="15" y="14" r="1"/>
  <queue id="desk" x="25" y="1.2" direction="180"/>
  <!-- people: n of them spread over dx by dy around x, y -->
  <agent x="4" y="3" n="6" dx="3" dy="3" type="0">
    <addwaypoint id="east"/>
    <addwaypoint id="west"/>
  </agent>
  <agent x="26" y="3" n="6" dx="3" dy="3" type="0">
    <addwaypoint id="west"/>
    <addwaypoint id="north"/>
    <addwaypoint id="east"/>
  </agent>
  <agent x="15" y="12" n="3" dx="2" dy="2" type="0">
    <addwaypoint id="east"/>
    <addqueue id="desk"/>
  </agent>
  <agent x="1" y="1.5" n="1" dx="0" dy="0" type="2"/>
  <attraction id="coffee" x="20" y="4" width="2" height="1" strength="1"/>
</scenario>
