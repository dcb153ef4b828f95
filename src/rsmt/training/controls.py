"""Training signals that make the sampler's controls act (docs/design.md §4.6): style-swap rows, moved targets and a
style term from a frozen style classifier.

In a plain training window the context, the target and the style clip share one style and the target is where the
captured motion went, so a sampler that ignores the style clip and reaches for the captured path has the lowest loss.
Three changes to some rows of each batch reward the controls instead:

- **Style-swap rows** (``style_swap``: the share of the batch's style-clip groups): the style clip is of another style
  Y than the window's X. There is no ground truth for "X's context and target, moved in Y's style", so these rows are
  scored by the target frame, foot contact (from the generated feet's own heights) and the style term only.
- **Style switches** (``switch_fraction`` of the swapped rows): the frames after the context come from a window of the
  clip's style Y, cut where its gait phase best matches the context's last frame and turned and moved so that its
  root and facing there are the context's; the ground truth cross-fades from the window's own continuation into Y's
  over :data:`CROSSFADE` frames (positions, phases, contacts lerped; 6D lerped and re-orthonormalised), as motion
  graphs blend, and the target is Y's. Every loss applies: "context X, target and style clip Y → turn into Y" with
  real supervision.
- **Pace switches** (``pace_switch`` of the rows not swapped): a style switch into a window of the row's own style
  whose root walks 1.8–2.6× the context's ground speed (:func:`pace_switches`): a faster gait of the same style,
  captured, as the truth of a row whose target is farther than its own gait would reach, where a time warp only
  replays the same gait faster (and its feet slide as much faster).
- **Moved targets** (``move_fraction`` of the other rows): the target's offset from the last context root is scaled
  by d ~ U(``move_min``, ``move_max``) on the ground (d = 1: unmoved; the benchmark's Table 3 asks d = 2 and d = −1),
  and the captured root path is moved by the same offset times a smooth ramp over the generated frames. Per-frame positions are scored relative to the root (the warped path alone would slide the
  feet), the target frame in absolute positions, plus contact; the phase losses, whose timing the move changes, are
  left out.
- **Turned targets** (``turn_fraction`` of the moved rows): before the move, the frames after the context are turned
  about the last context root by θ ~ U(−``turn_max``, ``turn_max``) times the same ramp (:func:`turn_targets`): the
  target lies and faces θ further round, the captured walk bent onto it; scored as the moved rows are.
- **Time warps** (``warp_fraction`` of the rows that are neither swapped nor moved): the captured frames after the
  context are resampled in time by a speed s ~ U(0.5, min(2, frames available / L)), so L generated frames do the
  motion of s·L captured ones (positions and phases interpolated, 6D rotations interpolated and re-orthonormalised,
  phase frequencies times s). The context and the per-frame losses are as captured: the same motion, faster or
  slower, which is what a changed duration asks (the benchmark's dt = 0.5 is s = 2).
- **The skate term** (``skate_weight``, every row): the benchmark's foot-skate measure on the generated feet, with
  contacts from their own heights (:func:`foot_skate`): the planted-feet signal for the rows whose captured feet no
  longer fit (moved, warped and swapped rows), where the contact term's captured contacts say nothing. With
  ``skate_lift`` its weights also lift a moving foot; the **ground term** (``ground_weight``, :func:`ground`) keeps
  the lowest foot on the floor (probes, not in the bundled recipe).
- **The style term** (``style_weight``, every row): the mean and standard deviation over time of a frozen style
  classifier's last two layers on the generated frames against the same statistics on a crop of the style clip of the
  generated length (the style guidance of SMooDi). The classifier is the benchmark's style classifier, never the
  style judge that scores the controls (:mod:`rsmt.models.judge`: other inputs, architecture and seed).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import torch

from rsmt import checkpoint as ckpt
from rsmt.assets import bundled
from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.data.features import heading_angle, style_features, yaw_quat
from rsmt.errors import DataError
from rsmt.motion import quat
from rsmt.motion.contacts import SKATE_HEIGHT, contact_height, skate_weight

STYLE_LAYERS = 2  # the classifier's last layers whose statistics the style term compares
CROSSFADE = 15  # frames over which a style switch's ground truth blends into the other style's motion


def load_style_model(folder: str, skeleton_names: list[str], device) -> torch.nn.Module:
    """The frozen style classifier of the style term ("" = the bundled one); it must read the cache's skeleton."""
    model, config = ckpt.load(folder or bundled("style-classifier"), "style-classifier")
    if config["skeleton"]["names"] != skeleton_names:
        raise DataError(f"{folder or 'the bundled style classifier'}: trained on another skeleton than the cache")
    for p in model.parameters():
        p.requires_grad_(False)
    return model.to(device).eval()


def layer_stats(model, x: torch.Tensor) -> list[tuple[torch.Tensor, torch.Tensor]]:
    """(B, T, 12J) raw style features -> (mean, std) over time of the classifier's last :data:`STYLE_LAYERS` layers,
    each (B, channels)."""
    return [(h.mean(dim=2), h.std(dim=2)) for h in model.layers(x)[-STYLE_LAYERS:]]


def style_distance(model, generated: torch.Tensor, clip: torch.Tensor) -> torch.Tensor:
    """(B,) L1 distance between the layer statistics of ``generated`` (B, L, 12J) and of ``clip`` (S, L, 12J), S
    clips each shared by B / S consecutive rows; the clip's side carries no gradient."""
    with torch.no_grad():
        want = layer_stats(model, clip)
    rows = generated.shape[0] // clip.shape[0]
    d = 0.0
    for (m, s), (wm, ws) in zip(layer_stats(model, generated), want):
        d = d + (m - wm.repeat_interleave(rows, 0)).abs().mean(-1) + (s - ws.repeat_interleave(rows, 0)).abs().mean(-1)
    return d / STYLE_LAYERS


def generated_style_features(positions: torch.Tensor, rot6d: torch.Tensor, before: torch.Tensor,
                             before_rot6d: torch.Tensor, spec) -> torch.Tensor:
    """(B, L, 12J) style features of generated frames (B, L, J, 3) / (B, L, J, 6), the first frame's velocity taken
    from the last context frame ``before`` (B, J, 3) / (B, J, 6)."""
    p = torch.cat([before[:, None], positions], dim=1)
    q = quat.from_6d(torch.cat([before_rot6d[:, None], rot6d], dim=1))
    return style_features(p, q, spec)[:, 1:]


def _contact_height(gt_feet: torch.Tensor, gt_contacts: torch.Tensor) -> torch.Tensor:
    """(4,) each foot joint's contact height in the batch (:func:`rsmt.motion.contacts.contact_height`: the median
    height of its ground-truth frames in contact), the benchmark's floor."""
    return contact_height(gt_feet[..., 1], gt_contacts)


def height_contacts(feet: torch.Tensor, gt_feet: torch.Tensor, gt_contacts: torch.Tensor) -> torch.Tensor:
    """Contact weights (B, L, 4) of generated foot joints (B, L, 4, 3) from their heights: 1 at the joint's contact
    height (:func:`_contact_height`), 0 from 2.5 cm above it."""
    return skate_weight(feet[..., 1] - _contact_height(gt_feet, gt_contacts))


def foot_skate(feet: torch.Tensor, gt_feet: torch.Tensor, gt_contacts: torch.Tensor, length: int,
               lift: float = 0.0, band: bool = False) -> torch.Tensor:
    """The benchmark's foot skate (:func:`rsmt.evaluation.metrics.foot_skate`) of generated foot joints ``feet``
    (B, L, 4, 3), differentiable: their speed from frame to frame (the first from the last context frame of
    ``gt_feet`` (B, T, 4, 3)) weighted by :func:`height_contacts` of their own heights (no gradient), averaged over
    the weighted frames. Unlike the contact term it needs no captured contacts, so it scores every row alike: moved,
    time-warped and swapped rows, whose captured feet are not where the generated ones should be planted. With
    ``lift`` the weights also pass a gradient to the heights (``lift`` times that of 2 − 2^{h/2.5}, unclamped below
    the contact height unless ``band``): a foot that moves near the floor is pushed up as well as slowed; the value is
    unchanged."""
    sl = slice(CONTEXT, CONTEXT + length)
    p = torch.cat([gt_feet[:, CONTEXT - 1:CONTEXT], feet], dim=1)
    v = ((p[:, 1:] - p[:, :-1]).pow(2).sum(-1) + 1e-8).sqrt()  # (B, L, 4) cm/frame, smooth at rest
    h = feet[..., 1] - _contact_height(gt_feet[:, sl], gt_contacts[:, sl]).detach()
    w = skate_weight(h).detach()  # height_contacts' weights, from the heights the lift also needs
    if lift:
        s = -lift * torch.pow(2.0, (h.clamp_min(0.0) if band else h) / SKATE_HEIGHT)
        w = w + (s - s.detach()) * (w > 0)
    return (v * w).sum() / (w > 0).sum().clamp_min(1)


def ground(feet: torch.Tensor, gt_feet: torch.Tensor, gt_contacts: torch.Tensor, length: int) -> torch.Tensor:
    """The lowest of the generated foot joints ``feet`` (B, L, 4, 3) above or under its contact height (the batch's,
    as :func:`height_contacts`), |cm| averaged over rows and frames: a walk keeps a foot on the floor, so a foot
    lifted to step leaves the other planted (the benchmark's lowest foot, as a loss)."""
    sl = slice(CONTEXT, CONTEXT + length)
    h = feet[..., 1] - _contact_height(gt_feet[:, sl], gt_contacts[:, sl]).detach()
    return h.min(dim=-1).values.abs().mean()


def _move_ramp(b, length: int) -> torch.Tensor:
    """(T,) the smoothstep over the ``length`` generated frames of a moved or turned row: 0 up to the last context
    frame, 1 at the target and after it."""
    t = torch.arange(b.pos.shape[1], dtype=b.pos.dtype, device=b.pos.device)
    s = ((t - (CONTEXT - 1)) / length).clamp(0.0, 1.0)
    s[CONTEXT + length - 1:] = 1.0
    return s * s * (3 - 2 * s)


def move_targets(b, length: int, moved: torch.Tensor, d: torch.Tensor):
    """A copy of the batch's pos / vel / positions with the root path of rows ``moved`` (B,) bool shifted on the
    ground by (d − 1)·(target root − last context root) (d (B,); the target's offset scaled by d) times a smoothstep
    ramp over the ``length`` generated frames: 0 at the context, 1 at the target."""
    tgt = CONTEXT + length - 1
    delta = (b.pos[:, tgt, 0] - b.pos[:, CONTEXT - 1, 0]) * ((d - 1) * moved.to(d.dtype))[:, None]
    delta = delta * delta.new_tensor([1.0, 0.0, 1.0])  # on the ground
    shift = _move_ramp(b, length)[None, :, None, None] * delta[:, None, None, :]  # (B, T, 1, 3)
    dshift = torch.diff(shift, dim=1, prepend=shift[:, :1])
    return b.pos + shift, b.vel + dshift, b.positions + shift


def turn_targets(b, length: int, turned: torch.Tensor, theta: torch.Tensor):
    """A copy of the batch with the frames after the context of rows ``turned`` (B,) bool turned about the vertical
    through the last context root by θ (B,; radians) times the same smoothstep ramp as :func:`move_targets`: 0 at the
    context, θ at the target and after it. Positions, per-frame displacements and (6D) rotations turn together: the
    captured walk bent onto a target turned by θ about where the context ends, facing θ more."""
    angle = _move_ramp(b, length)[None, :] * (theta * turned.to(theta.dtype))[:, None]  # (B, T)
    q = yaw_quat(angle)[:, :, None, :]
    still = (angle == 0)[:, :, None, None]  # frames left exactly as they are (the context, unturned rows)
    pivot = (b.pos[:, CONTEXT - 1, :1] * b.pos.new_tensor([1.0, 0.0, 1.0]))[:, None]  # (B, 1, 1, 3)
    about = lambda p: torch.where(still, p, quat.mul_vec(q, p - pivot) + pivot)  # noqa: E731
    pos, positions = about(b.pos), about(b.positions)
    step = lambda p: torch.diff(p, dim=1, prepend=p[:, :1])  # noqa: E731
    vel = b.vel + (step(pos) - step(b.pos))
    rot6d = torch.where(still, b.rot6d, torch.cat([quat.mul_vec(q, b.rot6d[..., :3]),
                                                   quat.mul_vec(q, b.rot6d[..., 3:])], -1))
    return replace(b, pos=pos, vel=vel, rot6d=rot6d, positions=positions)


def _lerp(x: torch.Tensor, y: torch.Tensor, w: torch.Tensor) -> torch.Tensor:
    """x (1 − w) + y w for (B, T, ...) tensors and per-frame weights w ((B, T) or (T,))."""
    w = w.reshape(*w.shape, *([1] * (x.dim() - 2))).to(x.dtype)
    return x * (1 - w) + y * w


def resample(x: torch.Tensor, tau: torch.Tensor) -> torch.Tensor:
    """x (B, T, ...) at the fractional frames tau (B, T) (within [0, T − 1]), linearly interpolated per row."""
    i0 = tau.floor().long()
    i1, a = (i0 + 1).clamp(max=x.shape[1] - 1), tau - i0
    shape = (*i0.shape, *([1] * (x.dim() - 2)))
    g = lambda i: torch.gather(x, 1, i.view(shape).expand_as(x))  # noqa: E731
    return _lerp(g(i0), g(i1), a)


EASE = 0.25  # an eased time warp's speed ramps over this share of the generated frames at each end


def _eased_time(u: torch.Tensor) -> torch.Tensor:
    """G(u) = ∫₀ᵘ g for the speed bump g of an eased warp (0 at u = 0 and 1, smoothstep ramps over EASE at each end,
    1 between): G(1) = 1 − EASE. ``u`` clamped to [0, 1]."""
    u = u.clamp(0.0, 1.0)
    ramp = lambda x: EASE * (x ** 3 - x ** 4 / 2)  # noqa: E731  ∫ of smoothstep(t / EASE) up to t = EASE·x
    return torch.where(u < EASE, ramp(u / EASE),
                       torch.where(u > 1 - EASE, (1 - EASE) - ramp((1 - u) / EASE), EASE / 2 + (u - EASE)))


def warp_time(speed: torch.Tensor, frames: int, length: int | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """The captured time each frame of a time-warped crop of ``frames`` frames shows, and the captured frames per
    frame there: ((B, frames), (B, frames)) float64, for ``speed`` (B,) (see :func:`time_warp`)."""
    k = torch.arange(frames, dtype=torch.float64, device=speed.device)
    s = speed.to(torch.float64)[:, None]
    if length is None:
        tau, rate = (CONTEXT - 1) + s * (k - (CONTEXT - 1)), s.expand(-1, frames)
    else:
        u = (k - (CONTEXT - 1)) / length
        bump = _eased_time(u) / (1 - EASE)  # 0 → 1 over the generated frames
        tau = (CONTEXT - 1) + length * (u.clamp(0, 1) + (s - 1) * bump) + (k - (CONTEXT - 1) - length).clamp(min=0)
        rate = torch.cat([s.new_ones(len(s), 1), torch.diff(tau, dim=1)], dim=1)
    return torch.where(k < CONTEXT, k, tau).clamp(0, frames - 1), rate


def time_warp(b, speed: torch.Tensor, length: int | None = None):
    """A copy of the batch with the frames after the context resampled at ``speed`` (B,) captured frames per frame
    (1: unchanged, exactly): frame k ≥ 10 shows captured time 9 + s·(k − 9), clamped to the crop. With ``length``
    (eased): the same captured time 9 + s·L at the target frame 9 + L, but the speed goes from 1 at the context to
    1 + (s − 1) / (1 − EASE) and back to 1 at the target (then 1), so the motion leaves the context and reaches the
    target at their captured velocities, as a transition of another duration between the same frames must."""
    B, T = b.pos.shape[:2]
    k = torch.arange(T, device=b.pos.device)
    tau, rate = warp_time(speed, T, length)
    warped = (speed != 1)[:, None, None] & (k >= CONTEXT)[None, :, None]  # (B, T, 1): resampled frames
    pos = resample(b.pos, tau)
    vel = torch.cat([b.vel[:, :CONTEXT], pos[:, CONTEXT:] - pos[:, CONTEXT - 1:-1]], dim=1)
    vel = torch.where(warped[..., None], vel, b.vel)
    rot = resample(b.rot6d, tau)
    rot = torch.where(warped[..., None], quat.orthonormalize_6d(rot), b.rot6d)
    freq = resample(b.frequency, tau)
    freq = torch.where(warped, freq * rate.to(freq.dtype)[:, :, None], freq)
    return replace(b, pos=pos, vel=vel, rot6d=rot, positions=resample(b.positions, tau),
                   phase=resample(b.phase, tau), contacts=resample(b.contacts, tau), frequency=freq)


def swap_style_clips(data, b, rng: np.random.Generator, clips: int, fraction: float, switch: float = 0.0) -> None:
    """Give ``round(fraction · groups)`` of the batch's style-clip groups a clip of another style (in place):
    ``b.swap`` (B,) bool marks their rows that have no ground truth, ``b.clip_style`` names each row's clip style;
    a ``switch`` share of those rows become style switches (:func:`switch_into`) and leave ``b.swap``."""
    B = len(b.style)
    groups = clips or B
    rows = B // groups
    own = b.style[0]
    others = [s for s in data.style_names if s != own and s in data.style_starts]
    k = int(round(fraction * groups))
    swap = np.zeros(B, dtype=bool)
    clip_style = list(b.style)
    if k and others:
        chosen = rng.choice(groups, k, replace=False)
        styles = [others[i] for i in rng.integers(0, len(others), k)]
        starts = np.array([data.style_starts[s][rng.integers(len(data.style_starts[s]))] for s in styles])
        b.style_clip = b.style_clip.clone()
        b.style_clip[torch.as_tensor(chosen)] = data.style_clips(starts)
        for g, s in zip(chosen, styles):
            swap[g * rows:(g + 1) * rows] = True
            clip_style[g * rows:(g + 1) * rows] = [s] * rows
    b.swap = torch.as_tensor(swap)
    b.clip_style = clip_style
    if switch and swap.any():
        rows = np.flatnonzero(swap & (rng.random(B) < switch))
        if len(rows):
            switch_into(data, b, rows, [data.by_style[clip_style[i]] for i in rows], rng)
            b.swap[torch.as_tensor(rows)] = False  # they have a ground truth: every loss applies


PACE_RANGE = (1.8, 2.6)  # a pace switch's donor walks this many times the context's ground speed


def window_paces(data) -> np.ndarray:
    """Each window's mean ground speed of the root (cm/frame) over its usable frames."""
    root = data.cache.arrays["positions"][:, 0, ::2]  # (N, 2): x, z
    out = np.empty(len(data.window_start))
    for k, (g, lo, hi) in enumerate(zip(data.window_start, data.crop_lo, data.crop_hi + data.crop)):
        out[k] = np.linalg.norm(np.diff(root[g + lo:g + hi], axis=0), axis=-1).mean()
    return out


def pace_switches(data, b, rng: np.random.Generator, fraction: float) -> None:
    """Make a ``fraction`` of the rows that are not swapped into pace switches, in place: style switches
    (:func:`switch_into`) into a window of the row's own style whose root walks :data:`PACE_RANGE` times the
    context's ground speed, so that the truth speeds the gait up (a faster gait of the same style, not the same gait
    replayed faster) and the target is that gait's. Rows without such a window stay as they are."""
    B = len(b.style)
    free = ~b.swap.numpy() if b.swap is not None else np.ones(B, dtype=bool)
    rows = np.flatnonzero(free & (rng.random(B) < fraction))
    root = b.positions[:, :CONTEXT, 0, ::2]
    pace = (root[:, 1:] - root[:, :-1]).norm(dim=-1).mean(1).numpy()  # (B,) the context's ground speed
    pools, keep = [], []
    for r in rows:
        own = data.by_style[b.style[r]]
        lo, hi = PACE_RANGE[0] * pace[r], PACE_RANGE[1] * pace[r]
        pool = own[(data.paces[own] >= lo) & (data.paces[own] <= hi)]
        if len(pool) and pace[r] > 0.5:
            pools.append(pool), keep.append(r)
    if keep:
        switch_into(data, b, np.array(keep), pools, rng)


def _phase_match(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Agreement of phase vectors (..., 2M) interleaved: amplitude-weighted cosine of each channel's angle, summed."""
    a2, b2 = a.reshape(*a.shape[:-1], -1, 2), b.reshape(*b.shape[:-1], -1, 2)
    return (a2 * b2).sum(-1).sum(-1)


def switch_into(data, b, rows: np.ndarray, pools: list[np.ndarray], rng: np.random.Generator) -> None:
    """Make ``rows`` of the batch switches into a window drawn from each row's ``pools`` entry (window indices), in
    place (module docstring)."""
    a = data.cache.arrays
    wins, starts = [], []
    for r, pool in zip(rows, pools):
        w = pool[rng.integers(len(pool))]
        cands = np.arange(data.crop_lo[w], data.crop_hi[w] + 1)
        ph = a["phase_vector"][data.window_start[w] + cands + CONTEXT - 1]
        wins.append(w)
        starts.append(int(cands[np.argmax(_phase_match(ph, b.phase[r, CONTEXT - 1].numpy()))]))
    d = data.gather(np.array(wins), np.array(starts))
    r = torch.as_tensor(rows)
    spec = data.spec
    # turn and move the donor so that its root and facing at the last context frame are the window's
    k = CONTEXT - 1
    turn = heading_angle(spec.facing(b.positions[r, k])) - heading_angle(spec.facing(d.positions[:, k]))
    q = yaw_quat(turn)[:, None, None, :]
    ground = torch.tensor([1.0, 0.0, 1.0])
    src, dst = d.positions[:, k, :1] * ground, b.positions[r, k, :1] * ground  # (n, 1, 3)
    place = lambda p: quat.mul_vec(q, p - src[:, None]) + dst[:, None]  # noqa: E731
    rot6 = lambda x: torch.cat([quat.mul_vec(q, x[..., :3]), quat.mul_vec(q, x[..., 3:])], dim=-1)  # noqa: E731
    T = b.pos.shape[1]
    t = torch.arange(T, dtype=torch.float32)
    s = ((t - k) / CROSSFADE).clamp(0.0, 1.0)
    w = s * s * (3 - 2 * s)  # 0 up to the last context frame, 1 from CROSSFADE frames after it
    mix = lambda x, y: _lerp(x, y, w)  # noqa: E731
    pos = mix(b.pos[r], place(d.pos))
    b.pos[r] = pos
    b.vel[r] = torch.cat([b.vel[r][:, :CONTEXT], pos[:, CONTEXT:] - pos[:, CONTEXT - 1:-1]], dim=1)
    b.positions[r] = mix(b.positions[r], place(d.positions))
    rot = quat.orthonormalize_6d(mix(b.rot6d[r], rot6(d.rot6d)))
    b.rot6d[r] = torch.cat([b.rot6d[r][:, :CONTEXT], rot[:, CONTEXT:]], dim=1)  # the context exactly as captured
    b.phase[r] = mix(b.phase[r], d.phase)
    b.contacts[r] = mix(b.contacts[r], d.contacts)
    b.frequency[r] = mix(b.frequency[r], d.frequency)
