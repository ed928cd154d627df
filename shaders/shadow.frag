// Depth-only pass: the fixed function writes depth; no colour attachment.

void main() {
}
