"""The Arrow wing: the Arrow patch tied to its flight equations in engineering units, the yardstick.

The reference and what is computed from it alone:

* :mod:`.aircraft`: sheet 1's constants;
* :mod:`.reference`: the equations of motion (sheet 1, in degrees, OCR damage
  repaired), the aerodynamic coefficients built from the function cards as
  the cards build them;
* :mod:`.trim`: steady level flight at a Mach number and altitude;
* :mod:`.modes`: the reference, or the patch, linearized about the trim, the
  modes named;
* :mod:`.envelope`: the level-flight envelope the cards allow.

The Arrow patch (``patches/arrow/``) against the reference:

* :mod:`.arrow`: which integrator carries each state and which input each
  control, read from the nets' quantities; the settings that put the patch at
  a state;
* :mod:`.static`: the static check, every amplifier in IC mode against the reference;
* :mod:`.scenario`: a scenario (trim, inputs, run length) read and flown;
* :mod:`.agreement`: the reference flown through the same inputs, each
  integrator compared;
* :mod:`.scaling`: each amplifier's peak voltage over the envelope runs;
* :mod:`.panel`: the display sheet's instrument lines read off a recording, for the panel's picture.

The machine half of the package (``netlist`` to ``recording``) knows nothing
of this wing; the wing imports it.
"""
