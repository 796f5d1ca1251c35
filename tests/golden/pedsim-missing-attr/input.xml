<scenario>
  <obstacle x1="0" y1="0" x2="10"/>
  <waypoint x="9" y="3" r="1"/>
  <agent x="two" y="3" n="2" type="0"/>
</scenario>
