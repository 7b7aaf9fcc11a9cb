"""Every XML file the project ships or writes is well-formed XML 1.0 with its namespaces
declared, read by a strict parser (Python's expat through xml.etree): any SSP or FMI tool
built on such a parser can then read it. Shipped: every committed .xml, .ssd, .ssv and .ssm
(the units' modelDescription.xml, the vehicle presets, the test FMUs' descriptions).
Written: the modelDescription.xml inside every packaged FMU, the SSDs of a study's plan, the
SSD of an .ssp from the `compose` writer, and a study's report folder (its SSDs and SVG
plots). The project writes no .ssm (SSP parameter mappings are refused on reading).
The Rust writer tests check the same with quick-xml (orchestrator/tests/integration/ssp.rs).
"""
import pathlib
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import pytest

from conftest import FMU_DIR, ROOT, compose, cosim, fmu_path

XML_SUFFIXES = {".xml", ".ssd", ".ssv", ".ssm"}


def shipped():
    """The committed XML files, relative to the repository root."""
    done = subprocess.run(["git", "-C", str(ROOT), "ls-files"], capture_output=True,
                          text=True, check=True)
    files = [line for line in done.stdout.splitlines()
             if pathlib.PurePath(line).suffix in XML_SUFFIXES]
    assert files, "git ls-files lists no XML file"
    return files


def parse(data, where):
    """Parse `data` (bytes) strictly; a failure names the file and the parser's reason
    (line and column)."""
    try:
        return ET.fromstring(data)
    except ET.ParseError as error:
        pytest.fail(f"{where} is not well-formed XML: {error}")


@pytest.mark.parametrize("path", shipped())
def test_every_shipped_xml_file_is_well_formed(path):
    parse((ROOT / path).read_bytes(), path)


def packaged_fmus():
    return sorted(FMU_DIR.glob("*.fmu")) + sorted(FMU_DIR.glob("fmi3/*.fmu"))


def test_every_packaged_model_description_is_well_formed():
    fmus = packaged_fmus()
    assert len(fmus) >= 14, f"{FMU_DIR} holds only {len(fmus)} FMUs: run `cargo fmu` first"
    for fmu in fmus:
        with zipfile.ZipFile(fmu) as z:
            for name in z.namelist():
                if pathlib.PurePath(name).suffix == ".xml":
                    parse(z.read(name), f"{fmu}!{name}")


def test_the_ssds_of_a_studys_plan_are_well_formed(tmp_path):
    plan = tmp_path / "plan"
    cosim("study", "--speeds", "60", "--realizations", "1", "--approach", "10",
          "--no-side-studies", "--fmu-dir", FMU_DIR, "--plan", plan)
    ssds = sorted(plan.rglob("*.ssd"))
    assert len(ssds) >= 3, ssds
    for ssd in ssds:
        root = parse(ssd.read_bytes(), ssd)
        assert root.tag == "{http://ssp-standard.org/SSP1/SystemStructureDescription}" \
                           "SystemStructureDescription"


def test_a_composed_ssp_is_well_formed(tmp_path):
    ssp = compose(tmp_path / "pair.ssp", f"road={fmu_path('road')}",
                  f"truck={fmu_path('truck_hs20')}", "truck.x[1]:road.x[1]",
                  "road.z[1]:truck.z_road[1]", "truck.speed=20", "road.detrend=false",
                  "stop=1", "step=0.01")
    with zipfile.ZipFile(ssp) as z:
        names = [n for n in z.namelist() if pathlib.PurePath(n).suffix in XML_SUFFIXES]
        assert "SystemStructure.ssd" in names
        for name in names:
            parse(z.read(name), f"{ssp}!{name}")


def test_a_studys_report_folder_holds_only_well_formed_xml(tmp_path):
    out = tmp_path / "study"
    cosim("study", "--speeds", "60", "--realizations", "1", "--couplings", "two-way",
          "--approach", "10", "--no-side-studies", "--fmu-dir", FMU_DIR, "--no-progress",
          "--out", out)
    files = [p for p in out.rglob("*") if p.suffix in XML_SUFFIXES | {".svg"}]
    assert any(p.suffix == ".svg" for p in files) and any(p.suffix == ".ssd" for p in files)
    for path in files:
        parse(path.read_bytes(), path)
