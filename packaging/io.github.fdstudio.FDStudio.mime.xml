<?xml version="1.0" encoding="UTF-8"?>
<!-- FD Studio project files (JSON with a "format" name); install to
     ~/.local/share/mime/packages/ and run update-mime-database (packaging/README.md). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-fdstudio-project">
    <comment>FD Studio project</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.fdstudio"/>
    <icon name="io.github.fdstudio.FDStudio"/>
  </mime-type>
</mime-info>
