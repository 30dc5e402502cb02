"""Widgets: the main window and its three panes (no maths here: that is fdstudio.core)."""
