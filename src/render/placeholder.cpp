// Placeholder until the snapshot renderer lands.
