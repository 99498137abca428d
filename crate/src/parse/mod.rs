//! Text input: point pairs and points from CSV-like text (to be written).
