"""The spring-network disk that models A and L share: the triangular lattice (lattice.py), its
springs linearised about rest (springs.py), the registry entry both models build on with its
paper settings (network_model.py), the start gap of a network disk on the wall (start_gap.py)
and its static contact law (pressing.py). No model lives here."""
