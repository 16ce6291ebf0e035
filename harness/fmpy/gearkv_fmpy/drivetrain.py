"""The drivetrain around GearMesh.fmu in Python: speed-source or PI motor on an input shaft, an
output shaft to a load (or the load torque on the gear directly), ADAMS STEP ramps.

The same equations as the Rust crate gear-drivetrain that gearkv uses, built from its JSON form
(``gearkv params --json``, key "drivetrain"). SI units: rad, rad/s, N·m, kg·m², s. Sign
conventions are GearMesh's: tau1 drives the pinion, tau2 loads the gear, both gears turn
positively in the driven sense.
"""
from dataclasses import dataclass, replace


@dataclass(frozen=True)
class StepRamp:
    """STEP(t, start_s, from, end_s, to): a cubic blend with zero slope at both ends."""
    start_s: float
    from_: float
    end_s: float
    to: float

    @classmethod
    def from_json(cls, d):
        return cls(float(d.get("start_s", 0.0)), float(d.get("from", 0.0)), float(d.get("end_s", 0.0)), float(d["to"]))

    @classmethod
    def constant(cls, value):
        return cls(0.0, value, 0.0, value)

    def _fraction(self, t):
        if self.end_s > self.start_s and self.start_s < t < self.end_s:
            return (t - self.start_s) / (self.end_s - self.start_s)
        return None

    def value(self, t):
        u = self._fraction(t)
        if u is not None:
            return self.from_ + (self.to - self.from_) * u * u * (3.0 - 2.0 * u)
        return self.from_ if t <= self.start_s else self.to

    def derivative(self, t):
        u = self._fraction(t)
        if u is None:
            return 0.0
        return (self.to - self.from_) * 6.0 * u * (1.0 - u) / (self.end_s - self.start_s)

    def integral(self, t):
        """The integral from 0 to t, exact."""
        if t <= self.start_s:
            return self.from_ * t
        before = self.from_ * min(t, self.start_s)
        d = self.end_s - self.start_s
        u = min((t - self.start_s) / d, 1.0) if d > 0 else 1.0
        during = d * (self.from_ * u + (self.to - self.from_) * (u ** 3 - 0.5 * u ** 4)) if d > 0 else 0.0
        after = self.to * (t - self.end_s) if t > self.end_s else 0.0
        return before + during + after


@dataclass(frozen=True)
class Shaft:
    stiffness_nm_per_rad: float
    damping_nm_s_per_rad: float = 0.0

    def torque(self, angle_a, speed_a, angle_b, speed_b):
        """Torque transmitted from side a to side b, N·m."""
        return self.stiffness_nm_per_rad * (angle_a - angle_b) + self.damping_nm_s_per_rad * (speed_a - speed_b)


@dataclass(frozen=True)
class GearSide:
    """Angles (rad) and speeds (rad/s) of pinion and gear, as GearMesh.fmu outputs them."""
    phi1: float = 0.0
    w1: float = 0.0
    phi2: float = 0.0
    w2: float = 0.0


@dataclass(frozen=True)
class State:
    motor_angle: float = 0.0
    motor_speed: float = 0.0
    pi_integral: float = 0.0
    load_angle: float = 0.0
    load_speed: float = 0.0

    def add(self, d, s):
        return State(self.motor_angle + s * d.motor_angle, self.motor_speed + s * d.motor_speed,
                     self.pi_integral + s * d.pi_integral, self.load_angle + s * d.load_angle,
                     self.load_speed + s * d.load_speed)


def _load_torque_fn(d):
    kind = d["type"]
    if kind == "constant":
        value = float(d["torque_nm"])
        return lambda t, w: value
    if kind == "step":
        ramp = StepRamp.from_json(d["torque"])
        return lambda t, w: ramp.value(t)
    if kind == "speed_proportional":
        c = float(d["coefficient_nm_s_per_rad"])
        return lambda t, w: c * w
    raise ValueError(f"load.torque.type = {kind!r}: expected constant, step or speed_proportional")


class Drivetrain:
    """A drivetrain from gear-drivetrain's JSON form."""

    def __init__(self, d):
        drive = d["drive"]
        self.kind = drive["type"]
        if self.kind not in ("speed_source", "pi_motor", "constant_torque"):
            raise ValueError(f"drive.type = {self.kind!r}: expected speed_source, pi_motor or constant_torque")
        if self.kind == "constant_torque":
            self.pinion_torque = float(drive["pinion_torque_nm"])
            self.gear_torque = float(drive["gear_torque_nm"])
            return
        self.speed = StepRamp.from_json(drive["speed"])
        self.angle_offset = float(drive.get("angle_offset_rad", 0.0))
        if self.kind == "pi_motor":
            self.jm = float(drive["inertia_kg_m2"])
            self.kp = float(drive["kp_nm_s_per_rad"])
            self.ki = float(drive["ki_nm_per_rad"])
            self.limit = float(drive["torque_limit_nm"])
            if not self.jm > 0:
                raise ValueError(f"drive.inertia_kg_m2 = {self.jm}: must be > 0")
        shaft = lambda s: None if s is None else Shaft(float(s["stiffness_nm_per_rad"]), float(s.get("damping_nm_s_per_rad", 0.0)))
        self.input_shaft = shaft(d.get("input_shaft"))
        self.output_shaft = shaft(d.get("output_shaft"))
        if self.input_shaft is None:
            raise ValueError("input_shaft is required unless drive.type = 'constant_torque'")
        load = d["load"]
        self.load_inertia = float(load["inertia_kg_m2"])
        self.load_torque = _load_torque_fn(load["torque"])
        if self.output_shaft is not None and not self.load_inertia > 0:
            raise ValueError(f"load.inertia_kg_m2 = {self.load_inertia}: must be > 0 with an output shaft")

    def motor(self, t, s):
        if self.kind == "speed_source":
            return self.speed.integral(t) + self.angle_offset, self.speed.value(t)
        return s.motor_angle, s.motor_speed

    def torques(self, t, s, g):
        """(tau1, tau2), N·m: on the pinion (driving) and on the gear (resisting)."""
        if self.kind == "constant_torque":
            return self.pinion_torque, self.gear_torque
        angle, speed = self.motor(t, s)
        tau1 = self.input_shaft.torque(angle, speed, g.phi1, g.w1)
        if self.output_shaft is not None:
            tau2 = self.output_shaft.torque(g.phi2, g.w2, s.load_angle, s.load_speed)
        else:
            tau2 = self.load_torque(t, g.w2)
        return tau1, tau2

    def derivatives(self, t, s, g):
        if self.kind == "constant_torque":
            return State()
        tau1, tau2 = self.torques(t, s, g)
        ma = ms = pi = la = ls = 0.0
        if self.kind == "pi_motor":
            error = self.speed.value(t) - s.motor_speed
            command = min(max(self.kp * error + self.ki * s.pi_integral, -self.limit), self.limit)
            ma, ms, pi = s.motor_speed, (command - tau1) / self.jm, error
        if self.output_shaft is not None:
            la = s.load_speed
            ls = (tau2 - self.load_torque(t, s.load_speed)) / self.load_inertia
        return State(ma, ms, pi, la, ls)

    def torque_rates(self, t, s, g, a1, a2):
        """d(tau1)/dt, d(tau2)/dt (N·m/s) given the pinion's and gear's accelerations."""
        if self.kind == "constant_torque":
            return 0.0, 0.0
        d = self.derivatives(t, s, g)
        _, motor_speed = self.motor(t, s)
        motor_acc = self.speed.derivative(t) if self.kind == "speed_source" else d.motor_speed
        i = self.input_shaft
        r1 = i.stiffness_nm_per_rad * (motor_speed - g.w1) + i.damping_nm_s_per_rad * (motor_acc - a1)
        o = self.output_shaft
        if o is not None:
            r2 = o.stiffness_nm_per_rad * (g.w2 - s.load_speed) + o.damping_nm_s_per_rad * (a2 - d.load_speed)
        else:
            eps = 1e-6
            r2 = (self.load_torque(t + eps, g.w2 + a2 * eps) - self.load_torque(t - eps, g.w2 - a2 * eps)) / (2 * eps)
        return r1, r2

    def advance(self, t, h, s, gear, substeps=1):
        """The state after [t, t + h] by RK4, the gear side a function of time."""
        n = max(1, int(substeps))
        dt = h / n
        for i in range(n):
            t0 = t + i * dt
            f = lambda tt, st: self.derivatives(tt, st, gear(tt))
            k1 = f(t0, s)
            k2 = f(t0 + 0.5 * dt, s.add(k1, 0.5 * dt))
            k3 = f(t0 + 0.5 * dt, s.add(k2, 0.5 * dt))
            k4 = f(t0 + dt, s.add(k3, dt))
            total = k1.add(k2, 2.0).add(k3, 2.0).add(k4, 1.0)
            s = s.add(total, dt / 6.0)
        if self.kind == "speed_source":
            angle, speed = self.motor(t + h, s)
            s = replace(s, motor_angle=angle, motor_speed=speed)
        return s

    def steady_start(self, w1, ratio, tau1, tau2):
        """The state in steady rotation at pinion speed w1 with the shafts pre-twisted (the
        same rule as gear-drivetrain's steady_start)."""
        s = State(motor_speed=w1, load_speed=w1 / ratio)
        if self.kind != "constant_torque" and self.output_shaft is not None:
            s = replace(s, motor_angle=tau1 / self.input_shaft.stiffness_nm_per_rad,
                        load_angle=-tau2 / self.output_shaft.stiffness_nm_per_rad)
        if self.kind == "pi_motor" and self.ki > 0:
            s = replace(s, pi_integral=tau1 / self.ki)
        return s
