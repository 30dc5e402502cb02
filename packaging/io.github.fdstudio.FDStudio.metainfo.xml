<?xml version="1.0" encoding="UTF-8"?>
<!-- Copyright FD Studio developers -->
<component type="desktop-application">
  <id>io.github.fdstudio.FDStudio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>

  <name>FD Studio</name>
  <summary>Design, teach and animate closed curves through their Fourier descriptors</summary>
  <developer id="io.github.fdstudio">
    <name>FD Studio developers</name>
  </developer>

  <description>
    <p>
      FD Studio turns a closed curve into its Fourier descriptors and lets you work on
      either side: drag the vertices and watch the spectrum change, or drag a frequency
      and watch it push or pull the circle. It animates one shape into another the ways
      Bertrand, Queval and Maître described in 1981.
    </p>
    <ul>
      <li>A spectrum editor: drag the amplitude and phase of any c(k), with a teaching overlay that shows where it pushes or pulls the circle</li>
      <li>Four interpolation modes: linear, high-frequency substitution, casting through smooth replications, and polar</li>
      <li>Progress laws (uniform, linear, ease and a curve you draw), onion skin, contact sheets and quality plots along the morph</li>
      <li>Import from SVG, images, font glyphs and point files; export PNG, SVG and GIF sequences and vertex data</li>
      <li>A headless command line and a Python API over the same engine</li>
    </ul>
    <p>
      A built-in guide reproduces the figures of the original paper step by step, for
      teachers and students of signal processing and for animators.
    </p>
  </description>

  <launchable type="desktop-id">io.github.fdstudio.FDStudio.desktop</launchable>
  <provides>
    <binary>fdstudio</binary>
    <mediatype>application/x-fdstudio-project</mediatype>
  </provides>

  <categories>
    <category>Graphics</category>
    <category>Education</category>
  </categories>
  <keywords>
    <keyword>Fourier</keyword>
    <keyword>shape</keyword>
    <keyword>morph</keyword>
    <keyword>interpolation</keyword>
    <keyword>animation</keyword>
  </keywords>

  <supports>
    <control>pointing</control>
    <control>keyboard</control>
  </supports>
  <requires>
    <display_length compare="ge">768</display_length>
  </requires>

  <content_rating type="oars-1.1"/>

  <releases>
    <release version="0.1.0" date="2026-12-12">
      <description>
        <p>First release: spectrum editor, four interpolation modes, exports and the guide.</p>
      </description>
    </release>
  </releases>
</component>
