<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="VGNIfTIReader"
                 class="vtkNIFTIImageReader"
                 label="NIfTI Reader (VG)">
      <Documentation
        short_help="Reads NIfTI-1 and NIfTI-2 images (.nii, .nii.gz, .hdr/.img)."
        long_help="VTK's vtkNIFTIImageReader as a ParaView reader: ParaView 5.11 ships none for NIfTI.">
        Reads a NIfTI image (.nii, .nii.gz, or an .hdr/.img pair) as image data with the file's
        voxel spacing; the origin is 0 and the qform/sform orientation is not applied (the
        reader's own convention). The point array is named after the file's data.
      </Documentation>
      <StringVectorProperty name="FileName"
                            command="SetFileName"
                            number_of_elements="1"
                            animateable="0"
                            panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The NIfTI file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="nii nii.gz hdr img img.gz"
                       file_description="NIfTI Image Files (VolumeGraphics)" />
      </Hints>
    </SourceProxy>
    <SourceProxy name="VGMarschnerLobb"
                 class="vtkVGMarschnerLobbSource"
                 label="VG Marschner-Lobb">
      <Documentation
        short_help="The Marschner-Lobb test signal on [-1,1]^3."
        long_help="Samples the Marschner-Lobb test signal on the cube [-1,1]^3 as float image data.">
        The Marschner-Lobb signal (Marschner and Lobb, 1994),
        rho(x,y,z) = (1 - sin(pi z/2) + alpha (1 + cos(2 pi f cos(pi r/2)))) / (2 (1 + alpha))
        with r = sqrt(x^2 + y^2), takes values in [0,1]. Most of its energy lies near the Nyquist
        rate of a 41^3 sampling, so it exposes reconstruction and classification errors that smooth
        test volumes hide. Point (i,j,k) lies at -1 + 2 (i,j,k) / (Dimensions - 1); the point array
        is called MarschnerLobb.
      </Documentation>

      <IntVectorProperty name="Dimensions"
                         command="SetDimensions"
                         number_of_elements="3"
                         default_values="41 41 41">
        <IntRangeDomain name="range" min="2 2 2" />
        <Documentation>
          Number of samples along x, y and z; at least 2 on every axis. 41^3 is the classic
          test size.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="Alpha"
                            command="SetAlpha"
                            number_of_elements="1"
                            default_values="0.25">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          alpha, the weight of the radial ripple against the linear ramp along z (0.25 in the
          original paper).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="Frequency"
                            command="SetFrequency"
                            number_of_elements="1"
                            default_values="6">
        <DoubleRangeDomain name="range" min="0" max="20" />
        <Documentation>
          f_M, the frequency of the radial ripple (6 in the original paper).
        </Documentation>
      </DoubleVectorProperty>

      <Hints>
        <ShowInMenu category="VolumeGraphics" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="VGClassify"
                 class="vtkVGClassifier"
                 label="VG Classify">
      <Documentation
        short_help="Scalars to RGBA through a colour map and an opacity function."
        long_help="Classifies a scalar image: every voxel gets the colour map's colour and the opacity function's opacity, as a 4-component RGBA point array.">
        VolumeGraphics' classification filter (vtkVGClassifier). Input: image data with a
        one-component point array of any numeric type. Output: the same geometry with one
        4-component point array "RGBA", not premultiplied: R, G, B from the colour map, A from
        the opacity function (the opacity per unit distance, uncorrected for any sample
        distance). The functions are sampled into the same table the VolumeGraphics mappers use,
        exactly per value for 8- and 16-bit data, within 1e-4 otherwise. NaN and Inf voxels
        become (0, 0, 0, 0).
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>Image data with a one-component point array to classify.</Documentation>
      </InputProperty>

      <StringVectorProperty name="SelectInputScalars"
                            label="Scalars"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array to classify (one component).</Documentation>
      </StringVectorProperty>

      <!-- The filter's own colour map and opacity function span the classified array's range:
           vtkVGClassifyInitializationHelper (Hints, below) rescales them when the proxy is
           initialized, in the GUI and in pvpython, whether or not the input has executed. -->
      <ProxyProperty name="ColorTransferFunction"
                     label="Color Map"
                     command="SetColorTransferFunction">
        <ProxyListDomain name="proxy_list">
          <Proxy group="lookup_tables" name="PVLookupTable" />
        </ProxyListDomain>
        <Documentation>
          The colour map (R, G, B of every voxel). By default a colour map of the filter's own
          (ParaView's default map) over the array's range; from Python any colour map works, for
          example GetColorTransferFunction('scalars'), which ParaView's colour map editor edits,
          and is used as given.
        </Documentation>
      </ProxyProperty>

      <ProxyProperty name="ScalarOpacityFunction"
                     label="Opacity Function"
                     command="SetScalarOpacityFunction"
                     panel_widget="transfer_function_editor">
        <RangedTransferFunctionDomain name="proxy_list">
          <Proxy group="piecewise_functions" name="PiecewiseFunction" />
          <RequiredProperties>
            <Property name="Input" function="Input" />
            <Property name="SelectInputScalars" function="ArraySelection" />
          </RequiredProperties>
        </RangedTransferFunctionDomain>
        <Documentation>
          The opacity function (A of every voxel, per unit distance). By default a ramp of the
          filter's own over the array's range, edited in the panel; from Python any opacity
          function works, for example GetOpacityTransferFunction('scalars'), and is used as
          given.
        </Documentation>
      </ProxyProperty>

      <IntVectorProperty name="OutputScalarType"
                         command="SetOutputScalarType"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="3" text="Unsigned Char" />
          <Entry value="10" text="Float" />
        </EnumerationDomain>
        <Documentation>
          Unsigned char RGBA (0 to 255, rounded to nearest: at most 0.5/255 off) or float RGBA
          (0 to 1).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfThreads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256" />
        <Documentation>
          At most this many threads (0: all cores). The output does not depend on it.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="VolumeGraphics" />
        <InitializationHelper class="vtkVGClassifyInitializationHelper" />
      </Hints>
    </SourceProxy>

    <SourceProxy name="VGLabelClassify"
                 class="vtkVGLabelClassifier"
                 label="VG Label Classify">
      <Documentation
        short_help="Integer label map to RGBA through a categorical colour map."
        long_help="Colours an integer label map (material tags): each annotated label gets its indexed colour, other labels become transparent.">
        VolumeGraphics' label classification (vtkVGLabelClassifier). Input: image data with a
        one-component integer point array of labels. Output: the same geometry with one
        4-component point array "RGBA": each label the colour map annotates gets the colour map's
        indexed colour for that annotation (ParaView's categorical colour maps: Interpret Values
        As Categories with annotations), every other label (0, 0, 0, 0).
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData" />
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1" />
        <Documentation>Image data with a one-component integer label array.</Documentation>
      </InputProperty>

      <StringVectorProperty name="SelectInputScalars"
                            label="Labels"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input" />
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The integer point array of labels.</Documentation>
      </StringVectorProperty>

      <ProxyProperty name="LookupTable"
                     label="Color Map"
                     command="SetLookupTable">
        <ProxyListDomain name="proxy_list">
          <Proxy group="lookup_tables" name="PVLookupTable" />
        </ProxyListDomain>
        <Documentation>
          The categorical colour map: its annotations are the labels, its indexed colours their
          colours. A map without annotations is an error. From Python, for example
          GetColorTransferFunction('labels') with InterpretValuesAsCategories = 1, Annotations
          and IndexedColors set.
        </Documentation>
      </ProxyProperty>

      <IntVectorProperty name="OutputScalarType"
                         command="SetOutputScalarType"
                         number_of_elements="1"
                         default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="3" text="Unsigned Char" />
          <Entry value="10" text="Float" />
        </EnumerationDomain>
        <Documentation>Unsigned char RGBA (the map's bytes) or float RGBA (those bytes / 255).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfThreads"
                         command="SetNumberOfThreads"
                         number_of_elements="1"
                         default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="256" />
        <Documentation>
          At most this many threads (0: all cores). The output does not depend on it.
        </Documentation>
      </IntVectorProperty>

      <Hints>
        <ShowInMenu category="VolumeGraphics" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="representations">
    <RepresentationProxy name="VGVolumeRepresentation"
                         class="vtkVGVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         si_class="vtkSIProxy"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation>
        ParaView's image volume representation rendered by the VolumeGraphics mappers: the
        colour map (LookupTable) and opacity function (ScalarOpacityFunction) are the
        representation's, edited with ParaView's colour map editor.
      </Documentation>

      <IntVectorProperty name="Technique"
                         command="SetTechnique"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Ray Cast" />
          <Entry value="1" text="Splat" />
        </EnumerationDomain>
        <Documentation>
          Ray Cast: vtkVGRayCastMapper (image order). Splat: vtkVGSplatMapper (object order).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="VGBlendMode"
                         label="Blend Mode"
                         command="SetVGBlendMode"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Composite" />
          <Entry value="1" text="Maximum Intensity" />
          <Entry value="2" text="Minimum Intensity" />
          <Entry value="3" text="Average Intensity" />
          <Entry value="4" text="Additive" />
          <Entry value="5" text="Isosurface" />
        </EnumerationDomain>
        <Documentation>
          How samples along a ray combine, with VTK's meaning: Composite (emission-absorption),
          Maximum / Minimum Intensity (the extreme scalar, classified), Average Intensity,
          Additive (X-ray), Isosurface (the Isosurfaces values).
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="SampleDistance"
                            command="SetSampleDistance"
                            number_of_elements="1"
                            default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Ray Cast: distance between samples along a ray in world units; 0 means half the
          smallest voxel spacing.
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="EarlyRayTerminationOpacity"
                            command="SetEarlyRayTerminationOpacity"
                            number_of_elements="1"
                            default_values="0.999">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Ray Cast, front to back: a ray stops once its opacity reaches this value; what is left
          out changes a channel by at most 1 minus the value (0.26/255 at the default 0.999,
          below what an 8-bit display shows). 1 disables it.
        </Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="OpacityModel"
                         command="SetOpacityModel"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact" />
          <Entry value="1" text="Taylor" />
        </EnumerationDomain>
        <Documentation>
          Opacity of one step of length ds: Exact 1 - exp(-mu ds), Taylor mu ds (error about
          (mu ds)^2 / 2).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="CompositeOrder"
                         command="SetCompositeOrder"
                         number_of_elements="1"
                         default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Front To Back" />
          <Entry value="1" text="Back To Front" />
        </EnumerationDomain>
        <Documentation>
          Compositing order; both give the same image up to rounding (early termination only
          front to back).
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ExactExtremum"
                         command="SetExactExtremum"
                         number_of_elements="1"
                         default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Ray Cast, Maximum and Minimum Intensity with linear interpolation: find the exact
          extreme of the trilinear reconstruction along each ray, cell by cell, instead of the
          extreme of samples SampleDistance apart. Thin bright (or dark) features between
          samples are not missed, the result never exceeds the true extreme, and SampleDistance
          has no effect. On by default: it is exact and faster than the sampled search at the
          default step; turn it off for a coarse, faster sampled search.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ExtremumRefinement"
                         command="SetExtremumRefinement"
                         number_of_elements="1"
                         default_values="0">
        <IntRangeDomain name="range" min="0" max="16" />
        <Documentation>
          Ray Cast, sampled Maximum and Minimum Intensity: after the extreme sample of each ray
          is found, this many halvings of the step about it (two samples each), keeping any
          more extreme value. A coarse step then reaches the RMSE of a much finer one; the
          result never exceeds the true extreme. No effect with ExactExtremum.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SplatMode"
                         command="SetSplatMode"
                         number_of_elements="1"
                         default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Axis Aligned Sheets" />
          <Entry value="1" text="Image Aligned Sheets" />
          <Entry value="2" text="EWA" />
        </EnumerationDomain>
        <Documentation>
          Splat: how footprints are composited: in sheets along the volume axis closest to the
          view direction, in sheets parallel to the image plane, or as elliptical weighted
          average splats.
        </Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="KernelRadius"
                            command="SetKernelRadius"
                            number_of_elements="1"
                            default_values="3">
        <DoubleRangeDomain name="range" min="0.5" max="16" />
        <Documentation>Splat: radius of the reconstruction kernel, in voxels.</Documentation>
      </DoubleVectorProperty>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <Documentation>Adds the VG Volume representation type for image data.</Documentation>
      <RepresentationType subproxy="VGVolumeRepresentation" text="VG Volume" />
      <SubProxy>
        <Proxy name="VGVolumeRepresentation"
               proxygroup="representations"
               proxyname="VGVolumeRepresentation" />
        <!-- As ParaView's own VolumeRepresentation: colour array, colour map and the other
             display settings follow the surface representation ... -->
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
        </ShareProperties>
        <!-- ... and the volume settings (opacity function, unit distance, shading, isosurface
             values, cropping) follow the Volume representation's, so ParaView's editors drive
             both. BlendMode is left out: VG Volume has its own, with every VTK blend mode. -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="BlendMode" />
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="VG Volume">
            <Property name="Technique" />
            <Property name="VGBlendMode" />
            <Property name="SampleDistance" />
            <Property name="EarlyRayTerminationOpacity" />
            <Property name="OpacityModel" />
            <Property name="CompositeOrder" />
            <Property name="ExactExtremum" />
            <Property name="ExtremumRefinement" />
            <Property name="SplatMode" />
            <Property name="KernelRadius" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator"
                                       mode="visibility"
                                       property="Representation"
                                       value="VG Volume" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
