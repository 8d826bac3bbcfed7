"""Every bad input gets ONE clear line naming the culprit, the right exit code, no result folder.

One table of malformed case keys, command options, API arguments and data files (issue 9).
Command-line rows run ``symmoor.cli.main`` in-process with the simulation itself replaced by
a tripwire: a bad input must be refused before any computation starts. Exit codes (docs/cli.md):
2 usage (argparse), 1 domain error.
"""

import math

import pytest

from symmoor.caseio import embedded_case_path
from symmoor.cli import main

SPAR = embedded_case_path().read_text()
CYLINDER = embedded_case_path("kim2010_cylinder.toml").read_text()   # base = the spar case


def edit(old, new):
    """The embedded case with ``old`` replaced by ``new`` (``old`` must occur)."""
    assert old in SPAR, old
    return SPAR.replace(old, new)


def cedit(old, new):
    """The embedded equivalent-cylinder case with ``old`` replaced by ``new``."""
    assert old in CYLINDER, old
    return CYLINDER.replace(old, new)


def no_lines():
    head, _, rest = SPAR.partition("[[mooring.line]]")
    return head + rest[rest.index("[hull]"):]


# (id, case text or None, extra CLI arguments, exit code, text the one line must contain)
CASE_ROWS = [
    ("bare Hs", edit("Hs_ft = 36.4", "Hs = 36.4"), [], 1, "environment.Hs has no unit suffix"),
    ("bare length", edit("length_ft = 10427", "length = 10427"), [], 1,
     "mooring.segment[1].length has no unit suffix"),
    ("bare water depth", edit("water_depth_ft = 7200", "water_depth = 7200"), [], 1,
     "mooring.water_depth has no unit suffix"),
    ("bare duration", edit("duration_s = 10800", "duration = 10800"), [], 1,
     "run.duration has no unit suffix"),
    ("bare density", edit("water_density_kgpm3", "water_density"), [], 1,
     "hull.water_density has no unit suffix"),
    ("unknown suffix", edit("Hs_ft = 36.4", "Hs_yd = 36.4"), [], 1, "unknown unit suffix _yd"),
    ("wrong-kind suffix", edit("Tp_s = 15.5", "Tp_ft = 15.5"), [], 1,
     "environment.Tp_ft: unit suffix _ft is not a unit of time"),
    ("undeclared unit system", 'units = "feet"\n' + SPAR, [], 1, "units = 'feet'"),
    ("negative Hs", edit("Hs_ft = 36.4", "Hs_ft = -36.4"), [], 1, "environment.Hs_ft"),
    ("nan Hs", edit("Hs_ft = 36.4", "Hs_ft = nan"), [], 1, "environment.Hs_ft"),
    ("inf Hs", edit("Hs_ft = 36.4", "Hs_ft = inf"), [], 1, "environment.Hs_ft"),
    ("text Hs", edit("Hs_ft = 36.4", 'Hs_ft = "big"'), [], 1, "environment.Hs_ft"),
    ("bool Hs", edit("Hs_ft = 36.4", "Hs_ft = true"), [], 1, "environment.Hs_ft"),
    ("zero Tp", edit("Tp_s = 15.5", "Tp_s = 0"), [], 1, "environment.Tp_s"),
    ("inf wave components", edit("wave_components = 600", "wave_components = inf"), [], 1,
     "wave_components"),
    ("zero wave components", edit("wave_components = 600", "wave_components = 0"), [], 1,
     "wave_components"),
    ("fractional wave components", edit("wave_components = 600", "wave_components = 1.5"), [],
     1, "wave_components"),
    ("fractional seed", edit("seed = 1                             # identical",
                             "seed = 1.5 # identical"), [], 1, "run.seed"),
    ("negative seed", edit("seed = 1                             # identical",
                           "seed = -1 # identical"), [], 1, "run.seed"),
    ("repeated seeds", edit("seed = 1                             # identical",
                            "seed = [1, 2, 1] # identical"), [], 1, "run.seed"),
    ("text seed", edit("seed = 1                             # identical",
                       'seed = "one" # identical'), [], 1, "run.seed"),
    ("inf duration", edit("duration_s = 10800", "duration_s = inf"), [], 1, "run.duration_s"),
    ("absurd duration", edit("duration_s = 10800", "duration_s = 1e8"), [], 1,
     "run.duration_s"),
    ("zero duration", edit("duration_s = 10800", "duration_s = 0"), [], 1, "run.duration_s"),
    ("zero output interval", edit("dt_out_s = 0.5", "dt_out_s = 0"), [], 1, "run.dt_out_s"),
    ("transient after the end", edit("transient_s = 1200", "transient_s = 20000"), [], 1,
     "run.transient_s"),
    ("negative transient", edit("transient_s = 1200", "transient_s = -1"), [], 1,
     "run.transient_s"),
    ("rtol 10", edit("rtol = 1e-6", "rtol = 10"), [], 1, "run.rtol"),
    ("rtol 1", edit("rtol = 1e-6", "rtol = 1"), [], 1, "run.rtol"),
    ("zero atol", edit("atol = 1e-6", "atol = 0"), [], 1, "run.atol"),
    ("repeated models", edit('models = ["static", "storm", "dual", "sls"]',
                             'models = ["sls", "sls"]'), [], 1, "run.models"),
    ("unknown model", edit('models = ["static", "storm", "dual", "sls"]',
                           'models = ["elastic"]'), [], 1, "elastic"),
    ("models not a list", edit('models = ["static", "storm", "dual", "sls"]', 'models = "sls"'),
     [], 1, "run.models"),
    ("malformed break", edit("[run]", '[run]\nbreaks = ["nine at noon"]'), [], 1,
     "run.breaks[0]"),
    ("break after the end", edit("[run]", '[run]\nbreaks = ["9@99999"]'), [], 1, "run.breaks"),
    ("break of line 10", edit("[run]", '[run]\nbreaks = ["10@100"]'), [], 1, "line 10"),
    ("a line breaking twice", edit("[run]", '[run]\nbreaks = ["9@100", "9@200"]'), [], 1,
     "run.breaks"),
    ("breaks not a list", edit("[run]", '[run]\nbreaks = "9@100"'), [], 1, "run.breaks"),
    ("jit not a bool", edit("jit = true", 'jit = "yes"'), [], 1, "run.jit"),
    ("unknown key", edit("[run]", "[run]\nbogus_key = 1"), [], 1, "bogus_key"),
    ("negative water depth", edit("water_depth_ft = 7200", "water_depth_ft = -7200"), [], 1,
     "water_depth"),
    ("zero water depth", edit("water_depth_ft = 7200", "water_depth_ft = 0"), [], 1,
     "water_depth"),
    ("text azimuth", edit("azimuth_deg = 55", 'azimuth_deg = "north"'), [], 1,
     "mooring.line[0].azimuth_deg"),
    ("zero diameter", edit("diameter_in = 10 ", "diameter_in = 0 "), [], 1, "diameter"),
    ("negative length", edit("length_ft = 10427", "length_ft = -10427"), [], 1, "length"),
    ("pretension fraction 1.5", edit("pretension_fraction = 0.20", "pretension_fraction = 1.5"),
     [], 1, "pretension_fraction"),
    ("zero pretension fraction", edit("pretension_fraction = 0.20", "pretension_fraction = 0"),
     [], 1, "pretension_fraction"),
    ("pretension below the hanging weight",
     edit("pretension_fraction = 0.20", "pretension_kips = 10"), [], 1, "pretension"),
    ("unknown material", edit('material = "polyester"', 'material = "steel"'), [], 1,
     "material"),
    ("unknown chain grade", edit('grade = "R5"                          # MBL',
                                 'grade = "R9" # MBL'), [], 1, "grade"),
    ("no lines", no_lines(), [], 1, "mooring.line"),
    ("centre of gravity above the metacentre", cedit("KG_ft = 100.0", "KG_ft = 200.0"), [], 1,
     "GM"),
    ("centre of gravity above the waterline", cedit("KG_ft = 100.0", "KG_ft = 400.0"), [], 1,
     "hull.KG"),
    ("negative hull diameter", cedit("diameter_ft = 150", "diameter_ft = -150"), [], 1,
     "diameter"),
    ("table step too coarse for Tp", edit("table_step_s = 0.25", "table_step_s = 10"), [], 1,
     "table_step"),
    ("wave band upside down", edit("wave_omega_high_radps = 2.5", "wave_omega_high_radps = 0.1"),
     [], 1, "wave_omega"),
    ("unknown heading", edit('heading = "toward -x"', 'heading = "toward north"'), [], 1,
     "heading"),
    ("unknown drift model", edit('drift_model = "cylinder"', 'drift_model = "magic"'), [], 1,
     "drift_model"),
    ("current profile lengths differ",
     edit("current_speed_ftps = [4.5, 4.5, 3.9, 3.3, 2.1]", "current_speed_ftps = [4.5, 4.5]"),
     [], 1, "current"),
    ("negative wind speed", edit("wind_speed_knot = 78.5", "wind_speed_knot = -1"), [], 1,
     "wind_speed"),
    ("repeated dofs", edit('dofs = ["surge", "sway", "heave", "roll", "pitch", "yaw"]',
                           'dofs = ["surge", "surge"]'), [], 1, "dofs"),
    ("no dofs", edit('dofs = ["surge", "sway", "heave", "roll", "pitch", "yaw"]', "dofs = []"),
     [], 1, "dofs"),
    ("title not text", edit('title = "OMAE2010', 'title = 5\nsubtitle = "OMAE2010'), [], 1,
     "title"),
    ("wiechert lists differ", edit("wiechert_r = [1.0, 1.0, 1.0]", "wiechert_r = [1.0, 1.0]"),
     [], 1, "wiechert"),
    ("zero wiechert tau", edit("wiechert_tau_s = [40.0, 120.0, 360.0]",
                               "wiechert_tau_s = [0.0, 120.0, 360.0]"), [], 1, "wiechert_tau"),
    ("wiechert model without arm times",
     edit("wiechert_r = [1.0, 1.0, 1.0]\nwiechert_tau_s = [40.0, 120.0, 360.0]", "").replace(
         'models = ["static", "storm", "dual", "sls"]', 'models = ["sls", "wiechert"]'), [], 1,
     "rope.wiechert_tau_s is missing: run.models lists the wiechert model"),
    ("wiechert option without arm times",
     edit("wiechert_r = [1.0, 1.0, 1.0]\nwiechert_tau_s = [40.0, 120.0, 360.0]", ""),
     ["--model", "wiechert"], 1, "rope.wiechert_tau_s is missing: --model lists the wiechert model"),
    ("creep arms without arm times",
     edit("wiechert_r = [1.0, 1.0, 1.0]\nwiechert_tau_s = [40.0, 120.0, 360.0]",
          'creep_arms = "wiechert"'), [], 1, "rope.wiechert_tau_s is missing"),
    ("wiechert shares without times", edit("wiechert_tau_s = [40.0, 120.0, 360.0]", ""), [], 1,
     "needs rope.wiechert_tau_s"),
    ("zero relaxation time", edit("tau_s = 120", "tau_s = 0"), [], 1, "tau"),
    ("zero strips", cedit("n_strips = 16", "n_strips = 0"), [], 1, "n_strips"),
    ("not TOML", "this is [not toml", [], 1, "not valid TOML"),
    ("binary file", b"\xff\xfe\x00garbage", [], 1, "case file"),
]

CLI_ROWS = [
    # (id, arguments (CASE and OUT filled in), exit code, text of the one line)
    ("duration inf", ["run", "--duration", "inf"], 2, "--duration"),
    ("duration nan", ["run", "--duration", "nan"], 2, "--duration"),
    ("duration negative", ["run", "--duration", "-5"], 2, "--duration"),
    ("duration text", ["run", "--duration", "long"], 2, "--duration"),
    ("duration absurd", ["run", "--duration", "1e8"], 1, "--duration"),
    ("transient beyond the run", ["run", "--duration", "20", "--transient", "30"], 1,
     "--transient"),
    ("transient negative", ["run", "--transient", "-1"], 2, "--transient"),
    ("seed fractional", ["run", "--seed", "1.5"], 2, "--seed"),
    ("seed repeated", ["run", "--seed", "1,2,1"], 2, "--seed"),
    ("seed backwards", ["run", "--seed", "3-1"], 2, "--seed"),
    ("seed negative", ["run", "--seed", "-1"], 2, "--seed"),
    ("model unknown", ["run", "--model", "elastic"], 2, "--model"),
    ("model repeated", ["run", "--model", "sls", "sls"], 1, "--model"),
    ("workers zero", ["run", "--workers", "0"], 2, "--workers"),
    ("workers negative", ["run", "--workers", "-3"], 2, "--workers"),
    ("workers fractional", ["run", "--workers", "1.5"], 2, "--workers"),
    ("break malformed", ["run", "--break", "9x"], 2, "--break"),
    ("break at inf", ["run", "--break", "9@inf"], 2, "--break"),
    ("break of line 10", ["run", "--break", "10@100"], 1, "--break 10@100"),
    ("break twice", ["run", "--break", "9@100", "--break", "9@200"], 1, "--break"),
    ("break after the end", ["run", "--duration", "20", "--break", "9@30"], 1, "--break 9@30"),
    ("case missing", ["run", "CASE/missing.toml"], 1, "not found"),
    ("case is a folder", ["run", "CASE"], 1, "is a folder"),
    ("out is a file", ["run", "--out", "FILE"], 1, "--out"),
    ("out is the working directory", ["run", "--out", "."], 1, "--out ."),
    ("unknown option", ["run", "--bogus"], 2, "--bogus"),
    ("linearize out is a file", ["linearize", "--out", "FILE"], 1, "--out"),
    ("linearize no periods", ["linearize", "--n-periods", "0"], 2, "--n-periods"),
    ("linearize negative period", ["linearize", "--period-min", "-1"], 2, "--period-min"),
    ("linearize periods upside down", ["linearize", "--period-min", "10", "--period-max", "1"],
     1, "--period-min"),
    ("linearize model repeated", ["linearize", "--model", "sls", "sls"], 1, "--model"),
    ("material out is a file", ["material", "--out", "FILE"], 1, "--out"),
    ("tau negative period", ["tau", "--natural-period", "-1"], 2, "--natural-period"),
    ("tau zero E0A", ["tau", "--e0a", "0"], 2, "--e0a"),
    ("tau data missing", ["tau", "CASE/missing.csv"], 1, "missing.csv"),
]


@pytest.fixture
def tripwire(monkeypatch):
    """Any simulation or model build fails the test: bad input must be refused before."""
    import symmoor.cli
    import symmoor.storm

    def boom(*a, **k):
        raise AssertionError("the computation started although the input is bad")

    monkeypatch.setattr(symmoor.storm, "run_storm", boom)
    monkeypatch.setattr(symmoor.cli, "run_storm", boom)
    monkeypatch.setattr(symmoor.storm.StormModel, "build", boom)
    monkeypatch.setattr(symmoor.cli, "build_parts", boom)


def _one_line(capsys, rc, code, text):
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == code, err
    if code == 2:               # argparse: a usage line, then "symmoor ...: error: ..."
        assert err[-1].startswith("usage:") is False and "error:" in err[-1], err
    else:
        assert len(err) == 1 and err[0].startswith("symmoor: error: "), err
        assert "Traceback" not in err[0]
    assert text in err[-1], err


@pytest.mark.parametrize("name, text, extra, code, match", CASE_ROWS, ids=[r[0] for r in CASE_ROWS])
def test_bad_case_file(name, text, extra, code, match, tmp_path, monkeypatch, capsys, tripwire):
    monkeypatch.chdir(tmp_path)
    case = tmp_path / "case.toml"
    (case.write_bytes if isinstance(text, bytes) else case.write_text)(text)
    rc = main(["run", str(case), "--out", "res", *extra])
    _one_line(capsys, rc, code, match)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["case.toml"]      # no folder


@pytest.mark.parametrize("name, args, code, match", CLI_ROWS, ids=[r[0] for r in CLI_ROWS])
def test_bad_option(name, args, code, match, tmp_path, monkeypatch, capsys, tripwire):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "FILE").write_text("precious")
    (tmp_path / "CASE").mkdir()
    args = [a.replace("CASE", str(tmp_path / "CASE")) for a in args]
    if "--out" not in args and args[0] != "tau":
        args += ["--out", "res"]
    with pytest.raises(SystemExit) if code == 2 else _nothing() as ex:
        rc = main(args)
    if code == 2:
        rc = ex.value.code
    _one_line(capsys, rc, code, match)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["CASE", "FILE"]
    assert (tmp_path / "FILE").read_text() == "precious"


class _nothing:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


def _api_rows():
    from symmoor import SLS, Wiechert, select_tau
    from symmoor.ropedata import load_rope_tests
    from symmoor.settings import StormSettings, check_settings

    def csv(tmp, text):
        p = tmp / "rope.csv"
        p.write_text(text)
        return p

    return [
        ("SLS text E0A", lambda tmp: SLS("30", 13, 120), "E0A"),
        ("SLS bool E0A", lambda tmp: SLS(True, 13, 120), "E0A"),
        ("SLS negative tau", lambda tmp: SLS(30, 13, -120), "tau"),
        ("SLS nan AE_inf", lambda tmp: SLS(30, math.nan, 120), "AE_inf"),
        ("Wiechert text arm", lambda tmp: Wiechert(13, [(1.0, "40")]), "tau_1"),
        ("storage stiffness at a negative period", lambda tmp: SLS(30, 13, 120).storage_stiffness(-10.0),
         "period"),
        ("damping ratio at a nan period", lambda tmp: SLS(30, 13, 120).damping_ratio(math.nan),
         "period"),
        ("natural period of a negative mass", lambda tmp: SLS(30, 13, 120).natural_period(-1.0),
         "mass"),
        ("workers 0", lambda tmp: check_settings(StormSettings(workers=0), 9), "--workers"),
        ("rope data without rows",
         lambda tmp: select_tau(load_rope_tests(csv(tmp, _TABLE1_HEADER + "\n")), 30, 13, 120),
         "no data rows"),
        ("tau selection with no informative point",
         lambda tmp: select_tau(load_rope_tests(), 30, 13, 120, band1=1e-3, band2=1e9),
         "no informative rope test point"),
        ("rope data missing column", lambda tmp: load_rope_tests(csv(tmp, "source,period_s\nx,10\n")),
         "column"),
        ("rope data text number", lambda tmp: load_rope_tests(csv(tmp, _TABLE1_HEADER + "\n" + _BAD_ROW)),
         "row"),
    ]


_TABLE1_HEADER = embedded_case_path().parent.parent.joinpath(
    "data", "table1_rope_stiffness.csv").read_text().splitlines()[0]
_BAD_ROW = ",".join(["oops"] * len(_TABLE1_HEADER.split(",")))


@pytest.mark.parametrize("row", range(13))
def test_bad_api_argument(row, tmp_path):
    name, call, match = _api_rows()[row]
    with pytest.raises((ValueError, TypeError)) as info:
        call(tmp_path)
    msg = str(info.value)
    assert match in msg and "\n" not in msg.strip(), (name, msg)


def test_the_table_is_large_enough():
    assert len(CASE_ROWS) + len(CLI_ROWS) + len(_api_rows()) >= 80
