"""The Arrow's flight equations in engineering units: the yardstick for the patch.

:mod:`.aircraft` holds sheet 1's constants; :mod:`.reference` the equations of
motion (sheet 1, in degrees, OCR damage repaired) with the aerodynamic
coefficients built from the function cards as the cards build them;
:mod:`.trim` finds steady level flight; :mod:`.modes` linearizes about it and
names the modes.
"""
