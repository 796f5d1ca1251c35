<?xml version="1.0"?>
<!DOCTYPE scenario [ <!ENTITY w "west"> ]>
<scenario>
  <waypoint id="a&amp;b" x="2" y="3" r="1"/>
  <waypoint id="&w;" x="20" y="3" r="1"/>
  <agent x="4" y="3" n="2"><addwaypoint id="a&amp;b"/><addwaypoint id="west"/></agent>
</scenario>
