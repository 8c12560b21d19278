# Type stubs of the arges module (python/arges_module.cpp), for editors and type checkers; the
# docstrings of the module itself say what each function does (help(arges.segment)).
import os
from typing import Any, Callable, Iterator, Literal, NamedTuple, Optional, Sequence, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str

Path = Union[str, os.PathLike[str]]
Vertices = npt.ArrayLike  # (n, 3) real numbers, any dtype or layout; or a mesh object (vertices, faces)
Faces = Optional[npt.ArrayLike]  # (m, 3) integers, any integer dtype; None when V is a mesh object
Labels = npt.ArrayLike  # (m,) integers, one per face
OptionValue = Union[int, float, str, bool]

class MeshError(ValueError):
    """A mesh arges cannot work on; `defect` names the failed check."""
    defect: str

class Part:
    """One part of a Segmentation: the core (label 0) or a limb."""
    @property
    def label(self) -> int: ...
    @property
    def kind(self) -> str: ...  # "core", "protrusion", "body" or "handle"
    @property
    def face_indices(self) -> npt.NDArray[np.int64]: ...
    @property
    def face_count(self) -> int: ...
    @property
    def area_fraction(self) -> float: ...
    @property
    def representative(self) -> Optional[int]: ...
    @property
    def source(self) -> Optional[int]: ...
    @overload
    def submesh(self, return_index: Literal[False] = False) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int32]]: ...
    @overload
    def submesh(self, return_index: Literal[True]) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int32], npt.NDArray[np.int64]]: ...

class Segmentation:
    """A segmentation of a mesh: labels, parts, the protrusion function, the salient vertices."""
    @property
    def labels(self) -> npt.NDArray[np.int32]: ...
    @property
    def parts(self) -> list[Part]: ...
    @property
    def pf(self) -> npt.NDArray[np.float64]: ...
    @property
    def salient(self) -> npt.NDArray[np.int32]: ...
    @property
    def salient_groups(self) -> npt.NDArray[np.int32]: ...
    @property
    def representatives(self) -> npt.NDArray[np.int32]: ...
    @property
    def groups(self) -> int: ...
    @property
    def arg_labels(self) -> npt.NDArray[np.int32]: ...
    @property
    def timings_ms(self) -> dict[str, float]: ...
    @property
    def part_count(self) -> int: ...
    @property
    def protrusion_count(self) -> int: ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...
    @property
    def faces(self) -> npt.NDArray[np.int32]: ...
    def to_svg(self, *, view_size: int = 480, salient: bool = True, boundaries: bool = True,
               title: str = "") -> str: ...

class ARG:
    """An attributed relational graph with the attribute policy that built it."""
    @property
    def attributes(self) -> str: ...
    @property
    def parameters(self) -> str: ...
    @property
    def node_count(self) -> int: ...
    @property
    def protrusion_count(self) -> int: ...
    @property
    def unary(self) -> list[npt.NDArray[np.float64]]: ...
    @property
    def binary(self) -> list[npt.NDArray[np.float64]]: ...
    def __eq__(self, other: object) -> bool: ...

# The repair options are the fields of arges::repair_options (cgal/repair.hpp), as read_mesh's
# docstring lists them from their declaration (tests/python/test_docs.py checks that these are
# they); segment's and arg's options, one set per method, are in their docstrings.
def read_mesh(
    path: Path, repair: bool = True, *, max_hole_perimeter: float = ...,
    max_patch_area: float = ..., keep_largest_component: bool = ...,
    min_kept_fraction: float = ..., max_loss: float = ...
) -> tuple[Vertices, npt.NDArray[np.int32], Optional[dict[str, Any]]]:
    """Reads (and by default repairs) an OFF, OBJ, PLY or STL file: (V, F, repair report)."""

def segment(V: Vertices, F: Faces = None, *, method: str = "merge_tree",
            **options: OptionValue) -> Segmentation:
    """Segments a closed manifold into a core and protrusions (arges segment)."""

def arg(V: Vertices, F: Faces, labels: Labels, *, attributes: str = "crsp+profile",
        **attribute_options: OptionValue) -> ARG:
    """The ARG of a segmentation."""

def distance(g: ARG, h: ARG, correspondence: bool = False,
             amplifier: str = "power",
             node_weights: str = "uniform") -> Union[float, tuple[float, dict[str, Any]]]:
    """The EMD between two ARGs, with the part pairs of the match when asked."""

def score_segmentation(V: Vertices, F: Faces, test: Labels,
                       reference: Union[Labels, Sequence[Labels]]) -> dict[str, Optional[float]]:
    """The Princeton Segmentation Benchmark's scores (Rand Index error, HD, GCE, LCE, CD)."""

def evaluate_retrieval(distances: npt.NDArray[np.float64], labels: Sequence[str],
                       e_measure_depth: int = 32, recall_levels: int = 20) -> dict[str, Any]:
    """NN, FT, ST, E, DCG (percent) of a distance matrix, for all and per class."""

def fuse_distances(parts: npt.NDArray[np.float64], whole: npt.NDArray[np.float64],
                   weight: float = 0.2) -> npt.NDArray[np.float64]:
    """parts / mean(parts) + weight * whole / mean(whole), means over pairs of objects."""

def read_seg(path: Path) -> npt.NDArray[np.int32]:
    """The per-face labels of a .seg file."""

def read_labels(path: Path) -> list[tuple[str, str, str]]:
    """A labels file as arges index reads it: [(name, path, class)]."""

def creature(*, limbs: int = 4, bend: float = 0.0, vertices: int = 4000, jitter: float = 0.0,
             seed: int = 1) -> tuple[Vertices, npt.NDArray[np.int32], npt.NDArray[np.int32]]:
    """A generated test shape with its ground-truth parts: (V, F, labels)."""


def laplace_beltrami_spectrum(V: Any, F: Any = None, k: int = 20) -> tuple[
        npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """The first k Laplace-Beltrami eigenpairs: (values (k,) times the area, vectors (n, k))."""

def heat_kernel_signature(V: Any, F: Any = None, times: Sequence[float] = (),
                          eigenpairs: int = 20) -> npt.NDArray[np.float64]:
    """The scale-free heat-kernel signature of every vertex at each time: (n, len(times))."""

def heat_kernel_histogram(V: Any, F: Any = None, *, eigenpairs: int = ..., t_min: float = ...,
                          t_max: float = ..., times: int = ..., bins: int = ...,
                          log_range: float = ...) -> npt.NDArray[np.float64]:
    """The whole surface's heat-kernel histogram: (times, bins), each row summing to 1."""

class Object(NamedTuple):
    """An object of a Database: its name, its class and its ARG."""
    name: str
    class_: str
    arg: ARG

MeshInput = Union[Path, tuple[npt.ArrayLike, npt.ArrayLike], Any]  # a path, (V, F) or a mesh object

class Database:
    """A retrieval database; its files are those of arges index."""
    def __init__(self, *, attributes: str = "crsp+profile", method: str = "merge_tree",
                 attribute_options: Union[None, str, dict[str, OptionValue]] = None,
                 global_weight: Optional[float] = None,
                 strict: bool = False, **options: OptionValue) -> None: ...
    @staticmethod
    def open(path: Path) -> Database: ...
    def save(self, path: Path) -> None: ...
    def index(self, paths: Union[Path, Sequence[Path]], labels: Optional[Sequence[str]] = None,
              *, names: Optional[Sequence[str]] = None, threads: int = 0,
              progress: Union[None, bool, Callable[[int, int], None]] = None, save_every: int = 32,
              save_to: Optional[Path] = None) -> dict[str, Any]: ...
    def query(self, V: Union[Vertices, Path], F: Faces = None, k: int = 10, *, amplifier: str = "power",
              node_weights: str = "uniform", threads: int = 0) -> list[tuple[str, str, float]]: ...
    def query_arg(self, g: ARG, k: int = 10, *, amplifier: str = "power",
                  node_weights: str = "uniform",
                  threads: int = 0) -> list[tuple[str, str, float]]: ...
    def arg_of(self, V: Union[Vertices, Path], F: Faces = None) -> ARG: ...
    def add(self, name: str, V: Union[Vertices, Path, ARG], F: Faces = None,
            cls: Optional[str] = None) -> None: ...
    def add_many(self, names: Sequence[str], meshes: Sequence[MeshInput], classes: Sequence[str],
                 *, threads: int = 0,
                 progress: Union[None, bool, Callable[[int, int], None]] = None) -> dict[str, Any]: ...
    def distance(self, a: Union[int, str, ARG], b: Union[int, str, ARG], *,
                 amplifier: str = "power", node_weights: str = "uniform") -> float: ...
    def distance_matrix(self, *, amplifier: str = "power", node_weights: str = "uniform",
                        threads: int = 0) -> npt.NDArray[np.float64]: ...
    def evaluate(self, *, classes: Optional[Sequence[str]] = None, amplifier: str = "power",
                 node_weights: str = "uniform", threads: int = 0) -> dict[str, Any]: ...
    def graph(self, i: int) -> ARG: ...
    def merge(self, others: Sequence[Database]) -> Database: ...
    def __len__(self) -> int: ...
    @overload
    def __getitem__(self, key: Union[int, str]) -> Object: ...
    @overload
    def __getitem__(self, key: slice) -> list[Object]: ...
    def __contains__(self, name: object) -> bool: ...
    def __delitem__(self, key: Union[int, str]) -> None: ...
    def __iter__(self) -> Iterator[Object]: ...
    @property
    def names(self) -> list[str]: ...
    @property
    def classes(self) -> list[str]: ...
    @property
    def skipped(self) -> list[tuple[str, str, str]]: ...
    @property
    def attributes(self) -> str: ...
    @property
    def attribute_parameters(self) -> str: ...
    @property
    def method(self) -> str: ...
    @property
    def method_parameters(self) -> str: ...
    @property
    def fusion(self) -> dict[str, float]: ...
    @property
    def repair_parameters(self) -> str: ...
    @property
    def labels_file(self) -> str: ...
