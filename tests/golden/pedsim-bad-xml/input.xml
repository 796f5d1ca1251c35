<scenario>
  <obstacle x1="0" y1="0" x2="10" y2="0"/>
  <agent x="2" y="3" n="2">
</scenario>
