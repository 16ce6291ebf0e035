"""Matplotlib figures (Agg backend: files only, no display needed)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def time_series(result, path, title):
    """Mesh force, DTE, pinion speed and torques against time."""
    t = result["time"]
    fig, ax = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    ax[0].plot(t, result["mesh_force"], lw=0.8, label="mesh_force")
    if "mesh_force_max" in result.dtype.names:
        ax[0].plot(t, result["mesh_force_max"], lw=0.6, alpha=0.7, label="mesh_force_max (per step)")
    ax[0].set_ylabel("N")
    ax[0].legend(loc="upper right", fontsize=8)
    ax[1].plot(t, result["dte"] * 1e6, lw=0.8)
    ax[1].set_ylabel("DTE, µm")
    ax[2].plot(t, result["w1"], lw=0.8)
    ax[2].set_ylabel("w1, rad/s")
    ax[3].plot(t, result["tau1"], lw=0.8, label="tau1")
    ax[3].plot(t, result["tau2"], lw=0.8, label="tau2")
    ax[3].set_ylabel("N·m")
    ax[3].set_xlabel("time, s")
    ax[3].legend(loc="lower right", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def kv_sweep(rows, path, title, natural_frequency_hz=None, z1=None):
    """Kv (and the contact-loss fraction) against pinion speed."""
    rpm = [r["speed_rpm"] for r in rows]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(rpm, [r["kv"] for r in rows], "o-", label="Kv (GearMesh.fmu, fmpy)")
    if natural_frequency_hz and z1:
        resonance = 60.0 * natural_frequency_hz / z1
        ax.axvline(resonance, color="grey", ls="--", lw=0.8, label=f"fm = fe at {resonance:.0f} r/min")
    ax.set_xlabel("pinion speed, r/min")
    ax.set_ylabel("Kv")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
