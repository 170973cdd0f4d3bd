<?xml version="1.0" encoding="UTF-8"?>
<!--Phis file was created by G+Smo 0.8.5-->
<xml>
 <Geometry type="TensorBSpline3" id="0">
  <Basis type="TensorBSplineBasis3">
   <Basis type="BSplineBasis" index="0">
    <KnotVector degree="1">0 0 0 0 0.5 0.5 </KnotVector>
   </Basis>
  </Basis>
  <coefs geoDim="3">1 0 0 
1.5 0 0 
1 0.25 75 
15 1.125 
0.8125 1.</coefs>
 </Geometry>
 <MultiPatch parDim="3" id="7">
  <patches type="irn_adge">999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999325</patches>
  <interfaces>6 3 4  1 1
</interfaces>
  <boundary>6 6
6 5
6 4
5679 0.257 0.5 
    0.683 0.383 0.5 
    0.683 0.383 0.5 
    0.474 0.3
0 3
3 6
0 1
</boundary>
 </MultiPatch>
</xml>

