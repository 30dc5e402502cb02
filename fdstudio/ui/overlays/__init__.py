"""Items drawn over the curve editor's plot by other features (teaching, onion skin).

An overlay is built as ``Overlay(document, plot_item)``: it adds its own graphics
items to the curve editor's ``pyqtgraph.PlotItem`` and redraws from the Document's
signals. The main window attaches overlays; the curve editor does not know them.
"""
