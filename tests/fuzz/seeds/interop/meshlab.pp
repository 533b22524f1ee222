1<!DOCTYPE PickedPoints>
<PickedPoints>
 <DocumentData>
  <DataFileName name="sphere.off"/>
  <templateName name="skull &amp; jaw"/>
 </DocumentData>
 <point x="0" y="0" z="1" active="1" name="nasion"/>
 <point x="1" y="0" z="0" active="0" name="bregma"/>
 <!-- a comment -->
 <point x="0.5" y="0.5" z="0.7" active="1" name="lambda &lt;L&gt;"/>
</PickedPoints>
