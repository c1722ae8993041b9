"""Beyond the thesis: studies the thesis could not afford (issue 13)."""
