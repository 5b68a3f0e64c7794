# Bridges and utilities (SocketCAN, LCM telemetry, plots, table generation) join here.
