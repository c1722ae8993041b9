"""The thesis models: disc and pads, the coupled system, pad contact, interface stiffness, Appendix I."""
