"""Build of the one compiled kernel (the wave-term panel integrals of the close-fit solver).

Everything else is in pyproject.toml. The extension is optional: where no C compiler is found the
install goes on and sim.sections.panel_integrals uses its numpy path (the same integrals, about
three times slower; tests/sim/sections/test_wave_kernel.py fails then, saying so).
"""

from setuptools import Extension, setup

setup(
    ext_modules=[
        Extension("sim.sections._wave_kernel", ["sim/sections/_wave_kernel.c"], optional=True),
    ],
)
