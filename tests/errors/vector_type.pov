camera { angle <1,2,3> }
