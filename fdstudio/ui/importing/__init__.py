"""The pieces of File ▸ Import… (:mod:`fdstudio.ui.import_dialog` runs it): reading a
source into the dialog's arguments (:mod:`~fdstudio.ui.importing.reading`), the options
dialog (:mod:`~fdstudio.ui.importing.dialog`) and its previews
(:mod:`~fdstudio.ui.importing.previews`)."""
