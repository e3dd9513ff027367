"""Post-process the built HTML book (placeholder filled in by the offline work)."""
import sys
print(f"postbuild: nothing to do for {sys.argv[1]}")
