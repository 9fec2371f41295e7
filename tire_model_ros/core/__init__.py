"""
The model-agnostic core (numpy only): parameters, the model protocol and registry.

:mod:`.schema` (the one validation vocabulary), :mod:`.errors`, :mod:`.parameters` (the
parameter container), :mod:`.model` (the tire-model protocol), :mod:`.registry`,
:mod:`.evaluation` (``evaluate``), :mod:`.conventions` (SAE J670 and ISO 8855 axes, the
vehicle's sides), :mod:`.wheels` (wheel names and sides), :mod:`.load_transfer` (the
example car's quasi-static load transfer), :mod:`.presets` (shipped tires), :mod:`.yaml_files` and
:mod:`.slip_properties` (what a model tells the transient-slip layer). Nothing here
imports a tire model, the wheel or transient layers, rclpy or anything above this layer.
"""
