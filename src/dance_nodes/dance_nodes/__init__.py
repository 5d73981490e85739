"""What every node of the workspace shares: its parameter schema (schema.py: the mechanism, parameters.py: the schemas) and the QoS profiles (qos.py)."""
