<ServerManagerConfiguration>
  <ProxyGroup name="sources">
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
</ServerManagerConfiguration>
