from rsmt.cli import main

raise SystemExit(main())
