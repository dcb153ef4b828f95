"""rsmt studio: the transition editor in the browser (see rsmt.studio.server)."""
