<?xml version="1.0" encoding="UTF-8"?>
<!-- A city written for hexswarm's tests, in the layout of rcrs-server's maps/<city>/map/map.gml:
     a road (100) between two buildings to the north (200, one floor; 201, two floors) and one to the
     south-west (202, one floor), in metres. Regenerate with the script in tests/rcrs/README.md. -->
<rcr:map xmlns:rcr="urn:roborescue:map:gml" xmlns:gml="http://www.opengis.net/gml" xmlns:xlink="http://www.w3.org/1999/xlink">
  <rcr:nodelist>
    <gml:Node gml:id="1">
      <gml:pointProperty><gml:Point><gml:coordinates>0.0,10.0</gml:coordinates></gml:Point></gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="2">
      <gml:pointProperty><gml:Point><gml:coordinates>58.0,10.0</gml:coordinates></gml:Point></gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="3">
      <gml:pointProperty><gml:Point><gml:coordinates>58.0,20.0</gml:coordinates></gml:Point></gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="4">
      <gml:pointProperty><gml:Point><gml:coordinates>0.0,20.0</gml:coordinates></gml:Point></gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="5">
      <gml:pointProperty><gml:Point><gml:coordinates>30.0,20.0</gml:coordinates></gml:Point></gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="6">
      <gml:pointProperty><gml:Point><gml:coordinates>30.0,30.0</gml:coordinates></gml:Point></gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="7">
      <gml:pointProperty><gml:Point><gml:coordinates>0.0,30.0</gml:coordinates></gml:Point></gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="8">
      <gml:pointProperty><gml:Point><gml:coordinates>58.0,30.0</gml:coordinates></gml:Point></gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="9">
      <gml:pointProperty><gml:Point><gml:coordinates>0.0,0.0</gml:coordinates></gml:Point></gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="10">
      <gml:pointProperty><gml:Point><gml:coordinates>20.0,0.0</gml:coordinates></gml:Point></gml:pointProperty>
    </gml:Node>
    <gml:Node gml:id="11">
      <gml:pointProperty><gml:Point><gml:coordinates>20.0,10.0</gml:coordinates></gml:Point></gml:pointProperty>
    </gml:Node>
  </rcr:nodelist>
  <rcr:edgelist>
    <gml:Edge gml:id="1000">
      <gml:directedNode orientation="-" xlink:href="#1"/>
      <gml:directedNode orientation="+" xlink:href="#2"/>
    </gml:Edge>
    <gml:Edge gml:id="1001">
      <gml:directedNode orientation="-" xlink:href="#2"/>
      <gml:directedNode orientation="+" xlink:href="#3"/>
    </gml:Edge>
    <gml:Edge gml:id="1002">
      <gml:directedNode orientation="-" xlink:href="#3"/>
      <gml:directedNode orientation="+" xlink:href="#4"/>
    </gml:Edge>
    <gml:Edge gml:id="1003">
      <gml:directedNode orientation="-" xlink:href="#4"/>
      <gml:directedNode orientation="+" xlink:href="#1"/>
    </gml:Edge>
    <gml:Edge gml:id="1004">
      <gml:directedNode orientation="-" xlink:href="#4"/>
      <gml:directedNode orientation="+" xlink:href="#5"/>
    </gml:Edge>
    <gml:Edge gml:id="1005">
      <gml:directedNode orientation="-" xlink:href="#5"/>
      <gml:directedNode orientation="+" xlink:href="#6"/>
    </gml:Edge>
    <gml:Edge gml:id="1006">
      <gml:directedNode orientation="-" xlink:href="#6"/>
      <gml:directedNode orientation="+" xlink:href="#7"/>
    </gml:Edge>
    <gml:Edge gml:id="1007">
      <gml:directedNode orientation="-" xlink:href="#7"/>
      <gml:directedNode orientation="+" xlink:href="#4"/>
    </gml:Edge>
    <gml:Edge gml:id="1008">
      <gml:directedNode orientation="-" xlink:href="#5"/>
      <gml:directedNode orientation="+" xlink:href="#3"/>
    </gml:Edge>
    <gml:Edge gml:id="1009">
      <gml:directedNode orientation="-" xlink:href="#3"/>
      <gml:directedNode orientation="+" xlink:href="#8"/>
    </gml:Edge>
    <gml:Edge gml:id="1010">
      <gml:directedNode orientation="-" xlink:href="#8"/>
      <gml:directedNode orientation="+" xlink:href="#6"/>
    </gml:Edge>
    <gml:Edge gml:id="1011">
      <gml:directedNode orientation="-" xlink:href="#9"/>
      <gml:directedNode orientation="+" xlink:href="#10"/>
    </gml:Edge>
    <gml:Edge gml:id="1012">
      <gml:directedNode orientation="-" xlink:href="#10"/>
      <gml:directedNode orientation="+" xlink:href="#11"/>
    </gml:Edge>
    <gml:Edge gml:id="1013">
      <gml:directedNode orientation="-" xlink:href="#11"/>
      <gml:directedNode orientation="+" xlink:href="#1"/>
    </gml:Edge>
    <gml:Edge gml:id="1014">
      <gml:directedNode orientation="-" xlink:href="#1"/>
      <gml:directedNode orientation="+" xlink:href="#9"/>
    </gml:Edge>
  </rcr:edgelist>
  <rcr:buildinglist>
    <rcr:building gml:id="200">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1004"/>
        <gml:directedEdge orientation="+" xlink:href="#1005"/>
        <gml:directedEdge orientation="+" xlink:href="#1006"/>
        <gml:directedEdge orientation="+" xlink:href="#1007"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="201">
      <gml:Face rcr:floors="2" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1008"/>
        <gml:directedEdge orientation="+" xlink:href="#1009"/>
        <gml:directedEdge orientation="+" xlink:href="#1010"/>
        <gml:directedEdge orientation="-" xlink:href="#1005"/>
      </gml:Face>
    </rcr:building>
    <rcr:building gml:id="202">
      <gml:Face rcr:floors="1" rcr:buildingcode="0" rcr:importance="1">
        <gml:directedEdge orientation="+" xlink:href="#1011"/>
        <gml:directedEdge orientation="+" xlink:href="#1012"/>
        <gml:directedEdge orientation="+" xlink:href="#1013"/>
        <gml:directedEdge orientation="+" xlink:href="#1014"/>
      </gml:Face>
    </rcr:building>
  </rcr:buildinglist>
  <rcr:roadlist>
    <rcr:road gml:id="100">
      <gml:Face>
        <gml:directedEdge orientation="+" xlink:href="#1000"/>
        <gml:directedEdge orientation="+" xlink:href="#1001"/>
        <gml:directedEdge orientation="+" xlink:href="#1002"/>
        <gml:directedEdge orientation="+" xlink:href="#1003"/>
      </gml:Face>
    </rcr:road>
  </rcr:roadlist>
  <rcr:spacelist/>
</rcr:map>
