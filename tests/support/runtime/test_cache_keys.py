"""The caches' keys follow the solver's code: every source file under the hashed folders, the C kernel
of the close-fit solver among them (a change of it must not leave a basis of the old kernel in use)."""

from __future__ import annotations

from support.runtime.model_cache import SOLVER_SOURCES, hash_sources


class _Recorder:
    def __init__(self) -> None:
        self.chunks: list[bytes] = []

    def update(self, data: bytes) -> None:
        self.chunks.append(data)


def test_the_solver_hash_reads_the_python_and_the_c_sources() -> None:
    rec = hash_sources(_Recorder(), SOLVER_SOURCES)
    names = set(rec.chunks[0::2])
    assert b"_wave_kernel.c" in names and b"closefit.py" in names and b"panel_integrals.py" in names
    assert not any(n.endswith(b".so") for n in names)
