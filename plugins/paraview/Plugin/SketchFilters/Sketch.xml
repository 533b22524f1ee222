<ServerManagerConfiguration>
  <!-- sketch3d: the reader of .sketch.json documents and the projection filters.
       Every proxy and property carries short_help/long_help; see docs/paraview.md. -->
  <ProxyGroup name="sources">
    <SourceProxy name="SketchDocumentReader" class="vtkSketchDocumentReader"
                 label="Sketch Document Reader">
      <Documentation
          short_help="Reads a sketch3d document (*.sketch.json)."
          long_help="Reads the fitted curves and the drawing planes of a sketch3d document.">
        Output 0 has the fitted curve of every stroke, one polyline per piece, with point arrays
        width, pressure, arc_length, surface, triangle_id, piece and stroke, cell arrays piece,
        stroke, label and color, and field data label, color and length (one per stroke).
        Output 1 has the drawing planes as quads.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation short_help="The document to read."
                       long_help="Path of the .sketch.json file.">
          A sketch3d document as written by the app or sketch3d-cli.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="SamplesPerSegment" command="SetSamplesPerSegment"
                         number_of_elements="1" default_values="16">
        <IntRangeDomain name="range" min="1" max="1024"/>
        <Documentation short_help="Curve points per Bézier segment."
                       long_help="How finely each cubic Bézier segment is sampled.">
          Each segment of the fitted curve is evaluated at this many equal parameter steps.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PlaneSize" command="SetPlaneSize" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation short_help="Half size of unbounded planes (0: automatic)."
                       long_help="Half the side of the square drawn for an unbounded plane.">
          Bounded planes are drawn at their own size. With 0, unbounded planes get half the
          diagonal of the curves.
        </Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Curves" index="0"/>
      <OutputPort name="Planes" index="1"/>
      <Hints>
        <ReaderFactory extensions="sketch.json" file_description="sketch3d document"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="SketchStrokeProjection" class="vtkSketchStrokeProjection"
                 label="Sketch Stroke Projection">
      <Documentation
          short_help="Projects a pen stroke onto a surface and fits a 3D curve."
          long_help="Casts a ray from the camera through every stroke sample onto the surface, then fits a curve.">
        The stroke is a polyline of display coordinates (x right, y up, pixels from the
        bottom-left corner of the viewport), or a CSV file x,y,pressure,time. The camera
        follows the sketch3d camera contract (vtkCamera parameters). Triangle ids are those of
        sketch3d-cli: polygons fan-triangulated in cell order. Under MPI every rank casts on its
        piece and the result equals the serial one; use Sketch Triangle Numbering before
        redistributing the surface.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation short_help="The surface to draw on."
                       long_help="Any dataset; its surface is extracted and triangulated.">
          Polygons are fan-triangulated in cell order, then triangle strips.
        </Documentation>
      </InputProperty>
      <InputProperty name="Stroke" port_index="1" command="SetInputConnection"
                     null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation short_help="The stroke: a polyline of display coordinates."
                       long_help="Point x, y are display pixels; point arrays pressure and time are optional.">
          The points of the first line cell in order (all points when there is none). Not
          needed when StrokeFileName is set.
        </Documentation>
        <Hints>
          <Optional/>
        </Hints>
      </InputProperty>
      <StringVectorProperty name="StrokeFileName" command="SetStrokeFileName"
                            number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation short_help="Stroke CSV (x,y,pressure,time); replaces the Stroke input."
                       long_help="A stroke file as sketch3d-cli project reads it.">
          CSV with the header x,y,pressure,time, one sample a row, display coordinates.
        </Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CameraFileName" command="SetCameraFileName"
                            number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation short_help="camera.json; replaces the camera properties when set."
                       long_help="A camera file as sketch3d-cli project reads it.">
          {"position", "focal_point", "view_up", "view_angle", "parallel_projection",
          "parallel_scale", "viewport"}.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="CameraPosition" command="SetCameraPosition"
                            number_of_elements="3" default_values="0 0 1">
        <DoubleRangeDomain name="range"/>
        <Documentation short_help="Camera position (eye)." long_help="vtkCamera position.">
          Where the camera is, in world coordinates.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraFocalPoint" command="SetCameraFocalPoint"
                            number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range"/>
        <Documentation short_help="Camera focal point." long_help="vtkCamera focal point.">
          The camera looks from its position towards this point.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraViewUp" command="SetCameraViewUp"
                            number_of_elements="3" default_values="0 1 0">
        <DoubleRangeDomain name="range"/>
        <Documentation short_help="Camera view up." long_help="vtkCamera view up vector.">
          The up direction of the view.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CameraViewAngle" command="SetCameraViewAngle"
                            number_of_elements="1" default_values="30">
        <DoubleRangeDomain name="range" min="0.0001" max="179"/>
        <Documentation short_help="Vertical view angle, degrees."
                       long_help="vtkCamera view angle (perspective projection).">
          The vertical field of view of a perspective camera.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CameraParallelProjection" command="SetCameraParallelProjection"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation short_help="Parallel (orthographic) projection."
                       long_help="vtkCamera parallel projection flag.">
          When on, rays are parallel to the view direction.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CameraParallelScale" command="SetCameraParallelScale"
                            number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation short_help="Half the viewport height in world units (parallel)."
                       long_help="vtkCamera parallel scale.">
          Used with parallel projection only.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ViewportSize" command="SetViewportSize"
                            number_of_elements="2" default_values="300 300">
        <DoubleRangeDomain name="range" min="1 1"/>
        <Documentation short_help="Viewport width and height, pixels."
                       long_help="The size of the view the stroke was drawn in.">
          Display coordinates run from 0 to the width and height.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Placement" command="SetPlacement" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="meshes"/>
          <Entry value="1" text="first-hit-depth"/>
        </EnumerationDomain>
        <Documentation short_help="Where samples land."
                       long_help="meshes: on the surface; first-hit-depth: on the view plane through the first hit.">
          As sketch3d-cli --placement.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OnMiss" command="SetOnMiss" number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="split"/>
          <Entry value="1" text="plane"/>
        </EnumerationDomain>
        <Documentation short_help="What a miss does."
                       long_help="split: the curve breaks; plane: carried at the last hit's depth.">
          As sketch3d-cli --on-miss.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TolerancePx" command="SetTolerancePx" number_of_elements="1"
                            default_values="0.5">
        <DoubleRangeDomain name="range" min="0.000001"/>
        <Documentation short_help="Fitting tolerance, pixels at the stroke's depth."
                       long_help="Every retained sample is within this of the curve.">
          As sketch3d-cli --tolerance-px.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SpacingPx" command="SetSpacingPx" number_of_elements="1"
                            default_values="2">
        <DoubleRangeDomain name="range" min="0.001"/>
        <Documentation short_help="Resampling step, pixels at the stroke's depth."
                       long_help="Hits are resampled by arc length at this step before fitting.">
          StrokeSettings spacing_px.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingPasses" command="SetSmoothingPasses"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation short_help="Smoothing passes before fitting."
                       long_help="Rounds of (1,2,1)/4 smoothing, ends and corners fixed.">
          StrokeSettings smoothing_passes.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CornerAngle" command="SetCornerAngle" number_of_elements="1"
                            default_values="70">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation short_help="Turns sharper than this (degrees) are corners."
                       long_help="The curve is not smoothed across corners.">
          StrokeSettings corner_angle_deg.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DepthJumpPx" command="SetDepthJumpPx" number_of_elements="1"
                            default_values="4">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation short_help="Depth step (pixel footprints) that splits the stroke."
                       long_help="A jump in depth between hits larger than this starts a new piece.">
          StrokeSettings depth_jump_px.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="WidthPx" command="SetWidthPx" number_of_elements="1"
                            default_values="3">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation short_help="Stroke width at full pressure, pixels."
                       long_help="Turned into world units at the stroke's depth (the width array).">
          StrokeSettings width_px.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SamplesPerSegment" command="SetSamplesPerSegment"
                         number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="1024"/>
        <Documentation short_help="Curve points per Bézier segment."
                       long_help="8 matches sketch3d-cli's VTP export.">
          Each fitted segment is evaluated at this many steps.
        </Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Camera">
        <Property name="CameraFileName"/>
        <Property name="CameraPosition"/>
        <Property name="CameraFocalPoint"/>
        <Property name="CameraViewUp"/>
        <Property name="CameraViewAngle"/>
        <Property name="CameraParallelProjection"/>
        <Property name="CameraParallelScale"/>
        <Property name="ViewportSize"/>
      </PropertyGroup>
      <PropertyGroup label="Fitting">
        <Property name="Placement"/>
        <Property name="OnMiss"/>
        <Property name="TolerancePx"/>
        <Property name="SpacingPx"/>
        <Property name="SmoothingPasses"/>
        <Property name="CornerAngle"/>
        <Property name="DepthJumpPx"/>
        <Property name="WidthPx"/>
        <Property name="SamplesPerSegment"/>
      </PropertyGroup>
      <OutputPort name="Curve" index="0"/>
      <OutputPort name="Projected Points" index="1"/>
      <Hints>
        <ShowInMenu category="sketch3d"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SketchCurveOnSurface" class="vtkSketchCurveOnSurface"
                 label="Sketch Curve On Surface">
      <Documentation
          short_help="Projects 3D polylines onto a surface and fits curves."
          long_help="Moves every polyline point to the nearest surface point or along a direction, then fits a curve.">
        Nearest points come from a BVH closest-point query; the direction mode casts rays
        through the same BVH as the stroke projection. Works serially and under MPI with the
        same result.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation short_help="The surface." long_help="Any dataset; its surface is triangulated.">
          Triangle ids follow the sketch3d numbering.
        </Documentation>
      </InputProperty>
      <InputProperty name="Curves" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation short_help="The 3D polylines to project."
                       long_help="Each line cell is one curve; without lines all points in order.">
          For example the Curves output of the document reader or a Poly Line Source.
        </Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Nearest"/>
          <Entry value="1" text="Direction"/>
        </EnumerationDomain>
        <Documentation short_help="Nearest surface point, or along a direction."
                       long_help="Nearest: closest point on the surface; Direction: the closest ray hit along Direction.">
          How each point finds its place on the surface.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Direction" command="SetDirection" number_of_elements="3"
                            default_values="0 0 -1">
        <DoubleRangeDomain name="range"/>
        <Documentation short_help="Projection direction (Direction mode)."
                       long_help="Rays leave each point along this vector.">
          Need not be unit length; must not be zero.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode"
                                   value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="BothWays" command="SetBothWays" number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation short_help="Also cast against the opposite direction."
                       long_help="The nearer of the two hits is kept.">
          Direction mode only.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Mode"
                                   value="1"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxDistance" command="SetMaxDistance" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation short_help="Points that would move farther are dropped (0: no limit)."
                       long_help="A dropped point splits the curve.">
          World units.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Tolerance" command="SetTolerance" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation short_help="Fitting tolerance, world units (0: automatic)."
                       long_help="0 uses 1/1000 of the polylines' bounding-box diagonal.">
          Every resampled point is within this of the fitted curve.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Spacing" command="SetSpacing" number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation short_help="Resampling step, world units (0: 4 x tolerance)."
                       long_help="Projected points are resampled by arc length before fitting.">
          World units.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingPasses" command="SetSmoothingPasses"
                         number_of_elements="1" default_values="2">
        <IntRangeDomain name="range" min="0" max="100"/>
        <Documentation short_help="Smoothing passes before fitting."
                       long_help="Rounds of (1,2,1)/4 smoothing, ends and corners fixed.">
          As for strokes.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CornerAngle" command="SetCornerAngle" number_of_elements="1"
                            default_values="70">
        <DoubleRangeDomain name="range" min="0" max="180"/>
        <Documentation short_help="Turns sharper than this (degrees) are corners."
                       long_help="The curve is not smoothed across corners.">
          As for strokes.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SamplesPerSegment" command="SetSamplesPerSegment"
                         number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="1024"/>
        <Documentation short_help="Curve points per Bézier segment."
                       long_help="How finely the fitted curve is sampled.">
          Each fitted segment is evaluated at this many steps.
        </Documentation>
      </IntVectorProperty>
      <OutputPort name="Curve" index="0"/>
      <OutputPort name="Projected Points" index="1"/>
      <Hints>
        <ShowInMenu category="sketch3d"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="SketchTriangleNumbering" class="vtkSketchTriangleNumbering"
                 label="Sketch Triangle Numbering">
      <Documentation
          short_help="Records sketch3d triangle ids (cell array sketch_first_triangle)."
          long_help="Apply before redistributing a surface so that triangle ids stay those of the whole mesh.">
        Each cell gets the id of the first triangle of its fan in the whole surface (polygons
        fan-triangulated in cell order, then strips), -1 for cells without triangles.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
        </DataTypeDomain>
        <Documentation short_help="The surface to number."
                       long_help="Polydata, or a dataset of 2D cells.">
          Pieces already distributed are numbered in rank order.
        </Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="sketch3d"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
