"""
The rclpy layer: everything that imports rclpy.

The node (``node.py``: wiring and its three parameter callbacks), its command line
(``arguments.py``), its message callbacks (``callbacks.py``), parameter declarations,
message io, diagnostics, the start, spin and stop shared by the three ROS programs
(``runtime.py``, ``shutdown.py``), and live bag play and record. The node holds no
physics: it calls the serving layer, which calls the tire model through the registry.
"""
