<scenario>
  <obstacle x1="0" y1="0" x2="10" y2="0"/>
  <waypoint id="east" x="9" y="3" r="1"/>
  <agent x="2" y="3" n="2" dx="1" dy="1" type="0">
    <addwaypoint id="eats"/>
    <addqueue id="desk"/>
  </agent>
</scenario>
