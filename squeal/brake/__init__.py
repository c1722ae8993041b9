"""Your own brake: a coupled disc-pad model from geometry or mesh files (parts, interface, model)."""
