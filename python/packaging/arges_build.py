"""The build backend of `pip install .` and `pip wheel .` (PEP 517), driving the project's CMake.

CMake stays the one description of the build: this backend configures the project with only
what the module needs, builds the `arges_python` target and packs the module and its stubs
(python/arges.pyi) into a wheel. No network and no build dependencies beyond CMake and the
packages scripts/setup installs, so pip runs it with `--no-build-isolation`:

    pip install --no-build-isolation .
    pip wheel --no-build-isolation -w dist .

The build folder is build/pip in the checkout (kept, so a second install rebuilds only what
changed); `--config-settings build-dir=DIR` chooses another, for example an existing build.
"""
import base64
import hashlib
import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import zipfile

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent


def _version():
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    return re.search(r"project\(arges VERSION ([0-9.]+)", text).group(1)


def _tag():
    """The wheel's tag: this interpreter and platform (cp311-cp311-linux_x86_64)."""
    version = f"{sys.version_info.major}{sys.version_info.minor}"
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"cp{version}-cp{version}-{platform}"


def _metadata():
    return (
        "Metadata-Version: 2.1\n"
        "Name: arges\n"
        f"Version: {_version()}\n"
        "Summary: Retrieval of 3D articulated objects by their parts: segmentation, "
        "attributed relational graphs, EMD\n"
        "Requires-Python: >=3.9\n"
        "Requires-Dist: numpy\n"
    )


def _build_module(config_settings):
    """Configures and builds the module; returns the folder holding arges*.so and arges.pyi."""
    settings = config_settings or {}
    build = pathlib.Path(settings.get("build-dir", ROOT / "build" / "pip")).resolve()
    cmake = shutil.which("cmake")
    if cmake is None:
        raise RuntimeError("arges: building the module needs CMake (scripts/setup installs it)")
    configure = [cmake, "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                 f"-DPython_EXECUTABLE={sys.executable}", "-DARGES_BUILD_TESTS=OFF",
                 "-DARGES_BUILD_BENCHMARKS=OFF", "-DARGES_INSTALL=OFF"]
    if shutil.which("ccache"):
        configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
    env = dict(os.environ, CCACHE_BASEDIR=str(ROOT))
    if not (build / "CMakeCache.txt").exists():
        subprocess.run(configure, check=True, env=env)
    subprocess.run([cmake, "--build", str(build), "--target", "arges_python", "-j",
                    str(os.cpu_count() or 1)], check=True, env=env)
    return build / "python"


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


def _write_wheel(wheel_directory, files):
    """Writes the wheel of `files` (name in the wheel -> bytes) and returns its file name."""
    dist_info = f"arges-{_version()}.dist-info"
    files = dict(files)
    files[f"{dist_info}/METADATA"] = _metadata().encode()
    files[f"{dist_info}/WHEEL"] = (
        "Wheel-Version: 1.0\nGenerator: arges_build\nRoot-Is-Purelib: false\n"
        f"Tag: {_tag()}\n").encode()
    record = [_record_line(name, data) for name, data in files.items()]
    record.append(f"{dist_info}/RECORD,,")
    files[f"{dist_info}/RECORD"] = ("\n".join(record) + "\n").encode()
    name = f"arges-{_version()}-{_tag()}.whl"
    with zipfile.ZipFile(pathlib.Path(wheel_directory) / name, "w", zipfile.ZIP_DEFLATED) as z:
        for member, data in files.items():
            z.writestr(member, data)
    return name


# --- PEP 517 hooks ------------------------------------------------------------------------------

def get_requires_for_build_wheel(config_settings=None):
    return []


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    folder = _build_module(config_settings)
    modules = sorted(folder.glob("arges*.so"))
    if len(modules) != 1:
        raise RuntimeError(f"arges: expected one module in {folder}, found {len(modules)}")
    files = {modules[0].name: modules[0].read_bytes(),
             "arges.pyi": (ROOT / "python" / "arges.pyi").read_bytes()}
    return _write_wheel(wheel_directory, files)


def get_requires_for_build_sdist(config_settings=None):
    return []


def build_sdist(sdist_directory, config_settings=None):
    """The tracked files of the checkout (git ls-files) as arges-VERSION.tar.gz."""
    import tarfile
    base = f"arges-{_version()}"
    tracked = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], check=True,
                             capture_output=True).stdout.decode().split("\0")
    name = f"{base}.tar.gz"
    with tarfile.open(pathlib.Path(sdist_directory) / name, "w:gz") as tar:
        for path in filter(None, tracked):
            tar.add(ROOT / path, arcname=f"{base}/{path}", recursive=False)
        with tempfile.NamedTemporaryFile("w", delete=False) as pkg:
            pkg.write(_metadata())
        tar.add(pkg.name, arcname=f"{base}/PKG-INFO")
        os.unlink(pkg.name)
    return name
