"""Open an sphfsi XDMF index in ParaView (run with pvbatch) and check what it sees.

usage: pvbatch --force-offscreen-rendering tools/pv_open.py OUT/snapshot.xdmf N_POINTS N_TIMES
Exits 1 unless ParaView reads N_TIMES time steps and N_POINTS points (as polyvertex cells) with
the documented point arrays at the last time."""
import sys

from paraview.simple import Xdmf3ReaderS

path, npts, ntimes = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
r = Xdmf3ReaderS(FileName=[path])
r.UpdatePipelineInformation()
times = list(r.TimestepValues or [])
r.UpdatePipeline(times[-1] if times else 0.0)
info = r.GetDataInformation()
names = sorted(r.PointData[i].GetName() for i in range(len(r.PointData)))
print(f"times {len(times)} points {info.GetNumberOfPoints()} cells {info.GetNumberOfCells()} arrays {names}")
need = {"position", "displacement", "velocity", "stress", "von_mises", "density", "body", "boundary", "damage"}
ok = (len(times) == ntimes and info.GetNumberOfPoints() == npts and info.GetNumberOfCells() == npts
      and need <= set(names))
sys.exit(0 if ok else 1)
