<?xml version="1.0" encoding="UTF-8"?>
<!-- The small test city's scenario, in the layout of rcrs-server's maps/<city>/map/scenario.xml. -->
<scenario:scenario xmlns:scenario="urn:roborescue:map:scenario">
  <scenario:refuge scenario:location="202" scenario:bedCapacity="10" />
  <scenario:civilian scenario:location="200" />
  <scenario:civilian scenario:location="100" />
  <scenario:civilian scenario:location="200" />
  <scenario:fire scenario:location="201" />
  <scenario:firebrigade scenario:location="100" />
  <scenario:policeforce scenario:location="100" />
  <scenario:firebrigade scenario:location="100" />
  <scenario:ambulanceteam scenario:location="202" />
  <scenario:firestation scenario:location="201" />
  <scenario:hydrant scenario:location="100" />
</scenario:scenario>
