"""JSBSim adapter: load a model, set the initial condition, trim, step, report SI state.

The adapter is thin: it converts units at the boundary (SI inside cosim), turns JSBSim's silent
failures (a failed trim, `run()` returning False, a NaN) into `AircraftError`s naming the aircraft
and the condition, and writes no files and opens no sockets (output is redirected to a throw-away
folder before the model is loaded and then disabled).
"""

from __future__ import annotations

import math
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import jsbsim
import numpy as np
from numba import njit

from cosim import config, resources
from cosim.config import num
from cosim.frames import FT_TO_M, IN_TO_M, LBF_TO_N, SLUG_TO_KG
from cosim.pilots.laws import PilotGains
from cosim.signals import AircraftState, Controls

TRIM_MODES = {"longitudinal": 0, "full": 1}
TRIM_TURN = 5


class AircraftError(RuntimeError):
    """JSBSim failed: the message names the aircraft and what happened."""


@dataclass(frozen=True)
class InitialCondition:
    alt_m: float = num(3048.0, 0.0, 20000.0)
    vt_mps: float = num(243.84, 20.0, 700.0)
    heading_deg: float = num(0.0, 0.0, 360.0)
    lat_deg: float = num(0.0, -89.0, 89.0)
    lon_deg: float = num(0.0, -180.0, 180.0)
    gamma_deg: float = num(0.0, -30.0, 30.0)
    bank_deg: float = num(0.0, -80.0, 80.0)  # non-zero: trim a steady coordinated turn


@dataclass(frozen=True)
class AircraftLimits:
    """The envelope a scripted pilot stays inside."""

    nz_max_g: float = num(2.5, 1.0, 9.5)
    nz_min_g: float = num(0.0, -3.0, 1.0)
    alpha_max_deg: float = num(15.0, 1.0, 40.0)
    bank_max_deg: float = num(30.0, 0.0, 180.0)


class EnvelopeWatch:
    """Ends a scripted flight that leaves its aircraft's envelope: the ground reached (height
    above the terrain at or below zero), or nz or alpha beyond `limits` by more than a margin
    for longer than a grace time (a pull's overshoot is not a departure). `check` raises
    AircraftError naming the limit, its file and the time."""

    MARGIN_G = 0.5
    MARGIN_ALPHA_DEG = 5.0
    GRACE_S = 0.5

    def __init__(self, cfg: AircraftConfig, terrain_m: float, dt_s: float, source: str) -> None:
        lim = cfg.limits
        self.name, self.source, self.terrain_m = cfg.name, source, terrain_m
        self.nz_lo, self.nz_hi = lim.nz_min_g - self.MARGIN_G, lim.nz_max_g + self.MARGIN_G
        self.alpha_hi_rad = math.radians(lim.alpha_max_deg + self.MARGIN_ALPHA_DEG)
        self.lim = lim
        self.grace_frames = max(1, int(round(self.GRACE_S / dt_s)))
        self.outside = 0  # consecutive frames beyond the envelope

    def check(self, s: AircraftState) -> None:
        if s.alt_m - self.terrain_m <= 0.0:
            raise AircraftError(
                f"{self.name}: reached the ground at t={s.t_s:.2f} s "
                f"(altitude {s.alt_m:.1f} m, terrain {self.terrain_m:.1f} m)"
            )
        nz, alpha = s.nz_g, s.alpha_rad
        if self.nz_lo <= nz <= self.nz_hi and alpha <= self.alpha_hi_rad:
            self.outside = 0
            return
        self.outside += 1
        if self.outside < self.grace_frames:
            return
        lim, what = self.lim, ""
        if nz > self.nz_hi:
            what = f"nz {nz:.2f} g above limits.nz_max_g {lim.nz_max_g:g} + {self.MARGIN_G:g}"
        elif nz < self.nz_lo:
            what = f"nz {nz:.2f} g below limits.nz_min_g {lim.nz_min_g:g} - {self.MARGIN_G:g}"
        else:
            what = (
                f"alpha {math.degrees(alpha):.1f} deg above limits.alpha_max_deg "
                f"{lim.alpha_max_deg:g} + {self.MARGIN_ALPHA_DEG:g}"
            )
        raise AircraftError(
            f"{self.name}: left its envelope ({self.source}) at t={s.t_s:.2f} s: {what} "
            f"for {self.GRACE_S:g} s"
        )


@dataclass(frozen=True)
class AircraftConfig:
    """One aircraft: which JSBSim model, where it starts, what it may fly."""

    name: str
    model: str
    role: Literal["fighter", "business_jet", "transport"]
    description: str = ""
    model_dir: str | None = None  # a folder beside the YAML holding a (corrected) model copy
    initial: InitialCondition = field(default_factory=InitialCondition)
    trim: Literal["longitudinal", "full"] = "full"
    afterburner_above: float | None = num(None, 0.0, 1.0)  # throttle above this lights it
    limits: AircraftLimits = field(default_factory=AircraftLimits)
    maneuvers: tuple[str, ...] = ("level",)
    pilot: PilotGains = field(default_factory=PilotGains)
    # an FCS yaw-damper term (rudder-command units) the scripted pilot may cancel in turns
    yaw_damper_property: str | None = None
    source_dir: str = config.internal("")  # the YAML's folder


def load_config(name_or_path: str | Path) -> AircraftConfig:
    """`f16` → aircraft/f16.yaml along the search path (cosim.resources); a path as given."""
    path = resources.find("aircraft", name_or_path)
    cfg = config.load(AircraftConfig, path)
    object.__setattr__(cfg, "source_dir", str(path.parent.resolve()))
    return cfg


def _model_dir(cfg: AircraftConfig) -> Path:
    """The folder of the model copy: beside the aircraft's YAML, else in the aircraft folders
    along the search path (a user's copy of a shipped YAML keeps using the shipped models)."""
    candidates = [Path(cfg.source_dir)] if cfg.source_dir else []
    candidates += resources.folders("aircraft")
    for d in candidates:
        if (d / cfg.model_dir / cfg.model).is_dir():
            return d / cfg.model_dir
    where = ", ".join(str(d) for d in candidates)
    raise config.ConfigError(
        f"{cfg.name}: model_dir: no '{cfg.model_dir}/{cfg.model}' folder in {where}"
    )


def model_files(cfg: AircraftConfig) -> list[Path]:
    """Every file of the JSBSim model this aircraft flies (its folder, recursively): what a
    run's result depends on besides the YAML (the stock engines and systems come with JSBSim's
    version)."""
    if cfg.model_dir is not None:
        folder = _model_dir(cfg) / cfg.model
    else:
        folder = Path(jsbsim.get_default_root_dir()) / "aircraft" / cfg.model
    return sorted(p for p in folder.rglob("*") if p.is_file())


class _Silenced:
    """Send the C++ library's stdout/stderr chatter to a file while a model loads."""

    def __enter__(self):
        self.log = tempfile.TemporaryFile(mode="w+")
        self.saved = [os.dup(1), os.dup(2)]
        os.dup2(self.log.fileno(), 1)
        os.dup2(self.log.fileno(), 2)
        return self

    def __exit__(self, *exc):
        os.dup2(self.saved[0], 1)
        os.dup2(self.saved[1], 2)
        for fd in self.saved:
            os.close(fd)
        self.log.seek(0)
        self.text = self.log.read()
        self.log.close()
        return False


class Aircraft:
    """A JSBSim aircraft stepped at `dt_s`; `state` is the state after the last step."""

    # inertial rates and their derivatives: what a gyro on the airframe measures
    _RATES = ("velocities/pi-rad_sec", "velocities/qi-rad_sec", "velocities/ri-rad_sec")
    _RATE_DOTS = (
        "accelerations/pidot-rad_sec2",
        "accelerations/qidot-rad_sec2",
        "accelerations/ridot-rad_sec2",
    )

    def __init__(self, cfg: AircraftConfig, dt_s: float = 1.0 / 120.0) -> None:
        self.cfg = cfg
        self.dt_s = dt_s
        jsbsim.FGJSBBase().debug_lvl = 0  # no start-up banner
        root = jsbsim.get_default_root_dir()
        self._outdir = tempfile.TemporaryDirectory(prefix="cosim-jsbsim-")
        fdm = jsbsim.FGFDMExec(root)
        fdm.set_debug_level(0)
        fdm.set_output_path(self._outdir.name)  # models with <output> write here, not in cwd
        with _Silenced() as quiet:
            if cfg.model_dir is not None:
                model_dir = _model_dir(cfg)
                ok = fdm.load_model_with_paths(
                    cfg.model,
                    str(model_dir),
                    os.path.join(root, "engine"),
                    os.path.join(root, "systems"),
                )
            else:
                ok = fdm.load_model(cfg.model)
        if not ok:
            why = quiet.text.strip()[-300:]
            raise AircraftError(f"{cfg.name}: JSBSim could not load model '{cfg.model}': {why}")
        fdm.disable_output()
        fdm.set_dt(dt_s)
        self.fdm = fdm
        pm = fdm.get_property_manager()
        self._pm = pm
        self._n_engines = 0
        while pm.hasNode(f"propulsion/engine[{self._n_engines}]/thrust-lbs"):
            self._n_engines += 1
        self._nodes: dict[str, object] = {}
        self._throttle_nodes = [
            self._node(f"fcs/throttle-cmd-norm[{i}]") for i in range(self._n_engines)
        ]
        self._ctl_nodes = [
            self._node(f"fcs/{n}-cmd-norm") for n in ("elevator", "aileron", "rudder")
        ]
        self.trim_controls = Controls()
        self.state: AircraftState
        self._yaw_trim_node = pm.get_node("fcs/yaw-trim-cmd-norm", False)
        self._yaw_damper_node = (
            self._node(cfg.yaw_damper_property) if cfg.yaw_damper_property else None
        )
        self.reset()

    def _node(self, name: str):
        node = self._nodes.get(name)
        if node is None:
            node = self._pm.get_node(name, False)
            if node is None:
                raise AircraftError(
                    f"{self.cfg.name}: model '{self.cfg.model}' has no property {name}"
                )
            self._nodes[name] = node
        return node

    def _get(self, name: str) -> float:
        return self._node(name).get_double_value()

    def reset(self, ic: InitialCondition | None = None) -> AircraftState:
        """Apply the initial condition, start the engines, raise the gear and trim."""
        ic = ic or self.cfg.initial
        fdm = self.fdm
        self.set_controls(Controls(throttle=0.5))  # a previous flight's stick must not bias trim
        fdm["ic/h-sl-ft"] = ic.alt_m / FT_TO_M
        fdm["ic/vt-fps"] = ic.vt_mps / FT_TO_M
        fdm["ic/psi-true-deg"] = ic.heading_deg
        fdm["ic/lat-geod-deg"] = ic.lat_deg
        fdm["ic/long-gc-deg"] = ic.lon_deg
        fdm["ic/gamma-deg"] = ic.gamma_deg
        fdm["ic/phi-deg"] = ic.bank_deg
        fdm["ic/beta-deg"] = 0.0
        for i in range(3):
            fdm[f"ic/{'pqr'[i]}-rad_sec"] = 0.0
        # resets every model (FCS integrators, fuel burnt, engines) before running the IC, so a
        # reset after a flight trims exactly like a fresh load
        with _Silenced():
            fdm.reset_to_initial_conditions(0)
        fdm["propulsion/set-running"] = -1  # all engines; without it a trim "succeeds" engine-dead
        fdm["gear/gear-cmd-norm"] = 0.0
        fdm["gear/gear-pos-norm"] = 0.0
        with _Silenced():
            try:
                fdm.do_trim(TRIM_TURN if ic.bank_deg else TRIM_MODES[self.cfg.trim])
            except jsbsim.TrimFailureError:
                raise AircraftError(
                    f"{self.cfg.name}: trim failed at {ic.alt_m:g} m, {ic.vt_mps:g} m/s, "
                    f"heading {ic.heading_deg:g} deg, bank {ic.bank_deg:g} deg"
                ) from None
        running = [self._get(f"propulsion/engine[{i}]/set-running") for i in range(self._n_engines)]
        if not all(r > 0 for r in running):
            raise AircraftError(f"{self.cfg.name}: engines not running after trim ({running})")
        self.trim_controls = self.controls()
        self.state = self._read_state()
        self._check(self.state, "after trim")
        return self.state

    def controls(self) -> Controls:
        e, a, r = (n.get_double_value() for n in self._ctl_nodes)
        thr = self._throttle_nodes[0].get_double_value() if self._throttle_nodes else 0.0
        yt = self._yaw_trim_node.get_double_value() if self._yaw_trim_node is not None else 0.0
        return Controls(elevator=e, aileron=a, rudder=r, throttle=thr, yaw_trim=yt)

    def set_controls(self, c: Controls) -> None:
        for node, v in zip(self._ctl_nodes, (c.elevator, c.aileron, c.rudder)):
            node.set_double_value(v)
        for node in self._throttle_nodes:
            node.set_double_value(c.throttle)
        if self._yaw_trim_node is not None:
            self._yaw_trim_node.set_double_value(c.yaw_trim)

    def step(self, c: Controls | None = None) -> AircraftState:
        """Apply controls (if given), advance one dt, return the new state."""
        if c is not None:
            self.set_controls(c)
        if not self.fdm.run():
            raise AircraftError(
                f"{self.cfg.name}: JSBSim run() returned False at t={self.state.t_s:.3f} s"
            )
        self.state, finite = self._read_state_checked()
        if not finite:
            self._check(self.state, f"at t={self.state.t_s:.3f} s")
        return self.state

    def get_property(self, name: str) -> float:
        """Read any JSBSim property by name (for diagnostics and tests)."""
        return self._get(name)

    def _check(self, s: AircraftState, when: str) -> None:
        values = (s.alt_m, s.vt_mps, s.roll_rad, s.pitch_rad, *s.f_cg_B_mps2, *s.omega_B_rps)
        if not all(math.isfinite(v) for v in values):
            raise AircraftError(f"{self.cfg.name}: JSBSim state is not finite (NaN/inf) {when}")

    def _read_state(self) -> AircraftState:
        return self._read_state_checked()[0]

    def _read_state_checked(self) -> tuple[AircraftState, bool]:
        """The state from JSBSim's properties (the vectors made by `_state_vectors`), and
        whether the values `_check` checks are finite."""
        if not hasattr(self, "_state_nodes"):  # every property of the state, cached once
            props = (
                ["simulation/sim-time-sec", "position/lat-geod-deg", "position/long-gc-deg"]
                + ["position/h-sl-ft", "velocities/vt-fps", "attitude/phi-rad"]
                + ["attitude/theta-rad", "attitude/psi-rad", "aero/alpha-rad", "aero/beta-rad"]
                + ["velocities/mach", "accelerations/gravity-ft_sec2", "inertia/mass-slugs"]
                + [f"forces/fb{a}-total-lbs" for a in "xyz"]
                + [f"metrics/eyepoint-{a}-in" for a in "xyz"]
                + [f"inertia/cg-{a}-in" for a in "xyz"]
                + list(self._RATES)
                + list(self._RATE_DOTS)
                + [f"velocities/v-{d}-fps" for d in ("north", "east", "down")]
            )
            self._state_nodes = [self._node(n) for n in props]
            self._thr_pos = self._pm.get_node("fcs/throttle-pos-norm", False)
        v = [n.get_double_value() for n in self._state_nodes]
        t, lat, lon, h_ft, vt_fps, phi, theta, psi, alpha, beta, mach, g_fps2 = v[:12]
        vec = np.empty((5, 3))
        finite = _state_vectors(np.array(v), vec)
        state = AircraftState(
            t_s=t,
            lat_deg=lat,
            lon_deg=lon,
            alt_m=h_ft * FT_TO_M,
            vt_mps=vt_fps * FT_TO_M,
            roll_rad=phi,
            pitch_rad=theta,
            yaw_rad=psi,
            alpha_rad=alpha,
            beta_rad=beta,
            mach=mach,
            g_mps2=g_fps2 * FT_TO_M,
            f_cg_B_mps2=vec[0],
            omega_B_rps=vec[1],
            omega_dot_B_rps2=vec[2],
            r_eye_B_m=vec[3],
            v_N_mps=vec[4],
            throttle_pos=self._thr_pos.get_double_value() if self._thr_pos is not None else 0.0,
            yaw_damper=self._yaw_damper_node.get_double_value() if self._yaw_damper_node else 0.0,
        )
        return state, finite


@njit("boolean(float64[::1], float64[:, ::1])", cache=True)
def _state_vectors(v, out):
    """The state's vectors from its properties v (in `_read_state_checked`'s order), SI, body
    axes, into out's rows: the specific force at the CG (forces over mass), ω, ω̇, the eye
    point less the CG (JSBSim's structural frame, x aft and z up, in inches, to body axes),
    the NED velocity. Compiled: in the interpreter these were a dozen small arrays a frame.
    True if the values `Aircraft._check` checks are finite."""
    k = LBF_TO_N / (v[12] * SLUG_TO_KG)
    for i in range(3):
        out[0, i] = v[13 + i] * k
        out[1, i] = v[22 + i]
        out[2, i] = v[25 + i]
        out[4, i] = v[28 + i] * FT_TO_M
    out[3, 0] = -(v[16] - v[19]) * IN_TO_M
    out[3, 1] = (v[17] - v[20]) * IN_TO_M
    out[3, 2] = -(v[18] - v[21]) * IN_TO_M
    finite = math.isfinite(v[3] * FT_TO_M) and math.isfinite(v[4] * FT_TO_M)
    finite = finite and math.isfinite(v[5]) and math.isfinite(v[6])
    for i in range(3):
        finite = finite and math.isfinite(out[0, i]) and math.isfinite(out[1, i])
    return finite
