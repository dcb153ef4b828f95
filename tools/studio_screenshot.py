"""docs/studio.png: the studio page in headless Chromium, mid-transition, with the target ghost, the trail and the
interpolation baseline beside it.

    OMP_NUM_THREADS=1 .venv/bin/python tools/studio_screenshot.py [--out docs/studio.png]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import threading
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(ROOT / "docs" / "studio.png"))
    ap.add_argument("--frame", type=int, default=32, help="the generated frame shown")
    args = ap.parse_args()
    from studio_speed import browser

    from rsmt.studio.server import Studio, make_server

    studio = Studio(cache_dir=tempfile.mkdtemp(prefix="rsmt-studio-shot-"))
    server = make_server(studio, 0, token=None)  # a local script: no token (as --no-token)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    d = browser(f"http://127.0.0.1:{server.server_address[1]}/")
    d.set_window_size(1400, 820)
    try:
        d.get(f"http://127.0.0.1:{server.server_address[1]}/")
        assert d.execute_async_script("window.studio.ready.then(arguments[0])")
        d.execute_script("""
            const $ = (id) => document.getElementById(id);
            $('context-clip').value = 'dataset-2_walk_active_031'; $('target-clip').value = 'dataset-2_walk_normal_023';
            $('style-clip').value = 'dataset-2_walk_elderly_017'; $('context-frame').value = 60;
            $('target-frame').value = 90; $('frames').value = 45; $('offset-x').value = 120; $('offset-z').value = -60;
            $('turn').value = 60; $('baseline').checked = true; $('trail').checked = true;
            $('context-clip').dispatchEvent(new Event('change'));""")
        r = d.execute_async_script("window.studio.generate().then(arguments[0])")
        assert r["ok"], r
        d.execute_script("""
            const s = window.studio, i = arguments[0], v = s.view;
            v.camera.position.copy(v.controls.target).add(v.camera.position.clone().set(230, 150, 340));
            const sc = document.getElementById('scrub');
            sc.value = i; sc.dispatchEvent(new Event('input'));
            s.show(i);
            document.getElementById('status').textContent = `frame ${i + 1}/${s.result.frames} of the transition ` +
              '(blue, its trail every 5th frame) to the target (orange); grey: interpolation';""", args.frame)
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        d.save_screenshot(args.out)
        print(f"wrote {args.out}")
    finally:
        d.quit()
        server.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
