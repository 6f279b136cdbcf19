//! fidget-peer: renders rangecast's nine Table 1 surfaces, or a model in
//! Fidget's .vm format, with Fidget's voxel renderer (interval culling of a
//! tile octree, then per-voxel evaluation) and prints one machine-readable
//! timing line per surface.

use fidget::{
    context::{Context, Node, Tree},
    jit::JitShape,
    raster::voxel::{self, EvalConfig, RenderConfig},
    render::{CancelToken, RenderHints, ThreadPool, VoxelSize},
    shape::{BoundShape, Shape},
    vm::VmShape,
};
use nalgebra::Matrix4;
use std::{
    io::Write,
    panic::{AssertUnwindSafe, catch_unwind},
    path::{Path, PathBuf},
    process::exit,
    time::Instant,
};

const FIDGET_VERSION: &str = "0.5.1"; // pinned with "=0.5.1" in Cargo.toml

const USAGE: &str = "\
usage: fidget-peer [--size N] [--z-voxels D] [--threads T] [--reps R] [--warmup W]
                   [--surface NAME|all | --model FILE.vm] [--evaluator jit|vm]
                   [--flip-z] [--isotropic] [--pgm DIR] [--depth-out DIR]

Renders rangecast's Table 1 surfaces with Fidget 0.5.1's 3D voxel renderer:
an orthographic depth image of an N x N x D voxel grid laid over the
surface's box (Fidget's [-1,1]^3 mapped onto the box by world_to_model),
viewed along -z (from above; --flip-z views from below). A pixel's depth is
the index + 1 of the topmost voxel with h < 0 (0: no such voxel). Voxel
(i, j, k) is Fidget's sample at its corner, model point
  x = lo_x + i dx,  y = hi_y - (j + 1) dy,  z = lo_z + k dz,
  dx = extent_x / N,  dy = extent_y / N,  dz = extent_z / D
(i, j in 0..N-1, k in 0..D-1; j is the image row, top first; with --flip-z,
z = hi_z - k dz). With --isotropic, x and y
share the larger half-extent h, centred on the box: dx = dy = 2h / N and the
grid starts at centre - h on both axes. With
--model, the model in FILE.vm (Fidget's .vm text, read by
Context::from_text) instead, rendered the same way over the box [-1,1]^3,
named by the file's stem in the output line.

Per surface: the shape is built (Context/Tree) and compiled (JitShape::new or
VmShape::new) once, before timing; then W warm-up renders and R timed
renders, each timed as the wall clock of the render call alone. Fidget
builds its evaluation tapes inside that call (the root tape and the
simplified per-tile tapes, JIT-assembled with --evaluator jit), so that work
is part of the timed render, as it is of any Fidget render.

The render runs on a rayon pool of exactly T threads made for it.

options:
  --size N          voxels along x and y: the image is N x N (default 512)
  --z-voxels D      voxels along z, the depth levels (default N)
  --threads T       threads in the render's rayon pool (default 2)
  --reps R          timed renders per surface (default 5)
  --warmup W        untimed renders before them (default 1)
  --surface NAME    one of the names below, or all (default all)
  --model FILE.vm   a model in Fidget's .vm format instead, over [-1,1]^3
  --evaluator E     jit or vm (default jit)
  --flip-z          look from below (mirror the box in z)
  --isotropic       the same scale on x and y: the larger half-extent of the
                    two, centred on the box (square voxel columns)
  --pgm DIR         also write DIR/<surface>-depth.pgm and -normal.ppm
  --depth-out DIR   also write DIR/<surface>-depth.bin: Fidget's depths of the
                    last render, N*N little-endian u32 in image order (row 0
                    at the top, +y), 0 where no voxel has h < 0
  -h, --help        this text

surfaces:
";

/// One Table 1 surface: its name, its equation (as text and as a tree), its
/// box as (lower, upper) corners.
struct Surface {
    name: &'static str,
    equation: &'static str,
    tree: fn() -> Tree,
    lo: [f32; 3],
    hi: [f32; 3],
}

fn x() -> Tree {
    Tree::x()
}
fn y() -> Tree {
    Tree::y()
}
fn z() -> Tree {
    Tree::z()
}

// Each tree is the equation as written in Table 1 (the "+" forms expanded):
// x^2 is square(), x^n is Tree::pow(n) (exponentiation by squaring). Fidget's
// Context merges repeated subexpressions when the tree is imported.
const SURFACES: &[Surface] = &[
    Surface {
        name: "sphere",
        equation: "x^2 + y^2 + z^2 - 1",
        tree: || x().square() + y().square() + z().square() - 1.0,
        lo: [-1.05, -1.05, -1.05],
        hi: [1.05, 1.05, 1.05],
    },
    Surface {
        name: "drop",
        equation: "4(x^2 + y^2) - (1 + z)(1 - z)^3",
        tree: || 4.0 * (x().square() + y().square()) - (1.0 + z()) * (1.0 - z()).pow(3),
        lo: [-0.7, -0.7, -1.05],
        hi: [0.7, 0.7, 1.05],
    },
    Surface {
        name: "drop-plus",
        equation: "4x^2 + 4y^2 - 1 + 2z - 2z^3 + z^4",
        tree: || {
            4.0 * x().square() + 4.0 * y().square() - 1.0 + 2.0 * z() - 2.0 * z().pow(3)
                + z().pow(4)
        },
        lo: [-0.7, -0.7, -1.05],
        hi: [0.7, 0.7, 1.05],
    },
    Surface {
        name: "torus",
        equation: "(x^2 + y^2 + z^2 - 1 - 0.25)^2 - 4(x^2 + y^2)",
        tree: || {
            (x().square() + y().square() + z().square() - 1.0 - 0.25).square()
                - 4.0 * (x().square() + y().square())
        },
        lo: [-2.55, -2.55, -1.55],
        hi: [2.55, 2.55, 1.55],
    },
    Surface {
        name: "double-torus",
        equation: "(4x^2(1 - x^2) - y^2)^2 + z^2 - 0.25",
        tree: || {
            (4.0 * x().square() * (1.0 - x().square()) - y().square()).square() + z().square()
                - 0.25
        },
        lo: [-1.1, -1.25, -0.55],
        hi: [1.1, 1.25, 0.55],
    },
    Surface {
        name: "double-torus-plus",
        equation: "16x^4 - 32x^6 - 8x^2y^2 + 16x^8 + 8x^4y^2 + y^4 + z^2 - 0.25",
        tree: || {
            16.0 * x().pow(4) - 32.0 * x().pow(6) - 8.0 * x().square() * y().square()
                + 16.0 * x().pow(8)
                + 8.0 * x().pow(4) * y().square()
                + y().pow(4)
                + z().square()
                - 0.25
        },
        lo: [-1.1, -1.25, -0.55],
        hi: [1.1, 1.25, 0.55],
    },
    Surface {
        name: "mitchell",
        equation: "4(x^4 + (y^2 + z^2)^2) + 17x^2(y^2 + z^2) - 20(x^2 + y^2 + z^2) + 17",
        tree: || {
            4.0 * (x().pow(4) + (y().square() + z().square()).square())
                + 17.0 * x().square() * (y().square() + z().square())
                - 20.0 * (x().square() + y().square() + z().square())
                + 17.0
        },
        lo: [-2.05, -2.05, -2.05],
        hi: [2.05, 2.05, 2.05],
    },
    Surface {
        name: "six-peak",
        equation: "(3x^2 - y^2)^2 y^2 - (x^2 + y^2)^4 - z",
        // Fidget draws the first voxel where h < 0, which for this height
        // field is the air above it: -h is the same surface, solid below.
        tree: || {
            z() - (3.0 * x().square() - y().square()).square() * y().square()
                + (x().square() + y().square()).pow(4)
        },
        lo: [-1.0, -1.0, -0.6],
        hi: [1.0, 1.0, 0.15],
    },
    Surface {
        name: "steiner",
        equation: "x^2y^2 + y^2z^2 + z^2x^2 + xyz",
        tree: || {
            x().square() * y().square()
                + y().square() * z().square()
                + z().square() * x().square()
                + x() * y() * z()
        },
        lo: [-0.8, -0.8, -0.8],
        hi: [0.8, 0.8, 0.8],
    },
];

#[derive(Clone, Copy, PartialEq)]
enum Evaluator {
    Jit,
    Vm,
}

impl Evaluator {
    fn name(self) -> &'static str {
        match self {
            Evaluator::Jit => "jit",
            Evaluator::Vm => "vm",
        }
    }
}

struct Options {
    size: u32,
    z_voxels: u32,
    threads: usize,
    reps: usize,
    warmup: usize,
    surface: String,
    model: Option<PathBuf>,
    evaluator: Evaluator,
    flip_z: bool,
    isotropic: bool,
    pgm: Option<PathBuf>,
    depth_out: Option<PathBuf>,
}

fn usage_and_exit(code: i32) -> ! {
    let mut text = USAGE.to_string();
    for s in SURFACES {
        text += &format!(
            "  {:<18} {}   box [{}, {}] x [{}, {}] x [{}, {}]\n",
            s.name, s.equation, s.lo[0], s.hi[0], s.lo[1], s.hi[1], s.lo[2], s.hi[2]
        );
    }
    if code == 0 {
        print!("{text}");
    } else {
        eprint!("{text}");
    }
    exit(code)
}

fn die(msg: &str) -> ! {
    eprintln!("fidget-peer: {msg} (see --help)");
    exit(2)
}

fn parse_args() -> Options {
    let mut o = Options {
        size: 512,
        z_voxels: 0, // --size's, when not given
        threads: 2,
        reps: 5,
        warmup: 1,
        surface: "all".into(),
        model: None,
        evaluator: Evaluator::Jit,
        flip_z: false,
        isotropic: false,
        pgm: None,
        depth_out: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let (key, inline) = match a.split_once('=') {
            Some((k, v)) if k.starts_with("--") => (k.to_string(), Some(v.to_string())),
            _ => (a.clone(), None),
        };
        let mut value = || -> String {
            inline
                .clone()
                .or_else(|| args.next())
                .unwrap_or_else(|| die(&format!("{key} needs a value")))
        };
        fn num<T: std::str::FromStr>(key: &str, v: String) -> T {
            v.parse()
                .unwrap_or_else(|_| die(&format!("{key}: bad number {v:?}")))
        }
        match key.as_str() {
            "-h" | "--help" => usage_and_exit(0),
            "--size" => o.size = num(&key, value()),
            "--z-voxels" => o.z_voxels = num(&key, value()),
            "--threads" => o.threads = num(&key, value()),
            "--reps" => o.reps = num(&key, value()),
            "--warmup" => o.warmup = num(&key, value()),
            "--surface" => o.surface = value(),
            "--model" => o.model = Some(PathBuf::from(value())),
            "--evaluator" => {
                o.evaluator = match value().as_str() {
                    "jit" => Evaluator::Jit,
                    "vm" => Evaluator::Vm,
                    v => die(&format!("--evaluator: {v:?} is neither jit nor vm")),
                }
            }
            "--flip-z" => o.flip_z = true,
            "--isotropic" => o.isotropic = true,
            "--pgm" => o.pgm = Some(PathBuf::from(value())),
            "--depth-out" => o.depth_out = Some(PathBuf::from(value())),
            _ => die(&format!("unknown argument {a:?}")),
        }
    }
    if o.size < 8 {
        die("--size must be at least 8");
    }
    if o.z_voxels == 0 {
        o.z_voxels = o.size;
    } else if o.z_voxels < 8 {
        die("--z-voxels must be at least 8");
    }
    if o.threads < 1 {
        die("--threads must be at least 1");
    }
    if o.reps < 1 {
        die("--reps must be at least 1");
    }
    if o.model.is_some() && o.surface != "all" {
        die("--model and --surface exclude each other");
    }
    if o.surface != "all" && !SURFACES.iter().any(|s| s.name == o.surface) {
        die(&format!("no surface named {:?}", o.surface));
    }
    o
}

/// What one output line renders: a surface's tree or a model file, imported
/// into a context, and its box.
struct Job {
    name: String,
    ctx: Context,
    root: Node,
    lo: [f32; 3],
    hi: [f32; 3],
}

impl Job {
    fn surface(s: &Surface) -> Job {
        let mut ctx = Context::new();
        let root = ctx.import(&(s.tree)());
        Job {
            name: s.name.into(),
            ctx,
            root,
            lo: s.lo,
            hi: s.hi,
        }
    }

    /// A .vm model over [-1,1]^3. Fidget's reader panics on some malformed
    /// lines (a line of spaces, a missing operand); that is caught and
    /// reported as this file's error, as its own errors are.
    fn model(path: &Path) -> Job {
        let fail = |why: String| -> ! { die(&format!("--model {}: {why}", path.display())) };
        let file = std::fs::File::open(path).unwrap_or_else(|e| fail(e.to_string()));
        let (ctx, root) = match catch_unwind(AssertUnwindSafe(|| Context::from_text(file))) {
            Ok(Ok(parsed)) => parsed,
            Ok(Err(e)) => fail(format!("not a .vm model: {e}")),
            Err(_) => fail("not a .vm model (Fidget's reader panicked, above)".into()),
        };
        let name = path
            .file_stem()
            .map_or("model".into(), |s| s.to_string_lossy().into_owned());
        Job {
            name,
            ctx,
            root,
            lo: [-1.0; 3],
            hi: [1.0; 3],
        }
    }
}

/// world_to_model: Fidget's world cube [-1,1]^3 onto the box [lo, hi],
/// model = center + half * world per axis (z mirrored with flip_z, so the
/// camera, which looks along -z in world space, looks up from below). With
/// isotropic, x and y both take the larger of their half-extents, so that a
/// voxel column is square.
///
/// Fidget's screen_to_world (fidget-core render/region.rs) comes first:
/// world = (screen - (N/2, N/2 - 1, N/2)) * 2/N with y negated, and a voxel
/// is evaluated at its integer screen corner (fidget-raster voxel.rs), so
/// voxel (i, j, k) is the model point
///   x = c_x + h_x (2i/N - 1),  y = c_y + h_y (1 - 2(j + 1)/N),  z = c_z + h_z (2k/D - 1).
/// screen_to_world scales every axis by 2 / (the least of N, N and D), so
/// each half-extent is scaled here by that least / the axis's own size: the
/// grid spans the box on every axis whatever D is.
fn box_transform(
    lo: [f32; 3],
    hi: [f32; 3],
    size: [u32; 3],
    flip_z: bool,
    isotropic: bool,
) -> Matrix4<f32> {
    let c = |i: usize| 0.5 * (lo[i] + hi[i]);
    let mut h = [0, 1, 2].map(|i| 0.5 * (hi[i] - lo[i]));
    if isotropic {
        let hxy = h[0].max(h[1]);
        h[0] = hxy;
        h[1] = hxy;
    }
    let least = *size.iter().min().unwrap() as f32;
    for (half, n) in h.iter_mut().zip(size) {
        *half *= least / n as f32;
    }
    let hz = if flip_z { -h[2] } else { h[2] };
    #[rustfmt::skip]
    let m = Matrix4::new(
        h[0], 0.0,  0.0, c(0),
        0.0,  h[1], 0.0, c(1),
        0.0,  0.0,  hz,  c(2),
        0.0,  0.0,  0.0, 1.0,
    );
    m
}

struct Stats {
    times_ms: Vec<f64>,
    image: voxel::Image,
}

fn run_renders<F: fidget::eval::Function + RenderHints>(
    shape: Shape<F>,
    cfg: &RenderConfig,
    pool: &ThreadPool,
    warmup: usize,
    reps: usize,
) -> Stats {
    let bound: BoundShape<F, f32> =
        BoundShape::try_from(shape).unwrap_or_else(|_| die("a variable other than x, y and z"));
    let eval = EvalConfig {
        tile_sizes: None, // Fidget's defaults for the evaluator (RenderHints::tile_sizes_3d)
        threads: Some(pool),
        cancel: CancelToken::new(),
    };
    let render = || voxel::render(bound.clone(), cfg, &eval).expect("never cancelled");
    let mut image = None;
    for _ in 0..warmup {
        image = Some(std::hint::black_box(render()));
    }
    let mut times_ms = Vec::with_capacity(reps);
    for _ in 0..reps {
        let t0 = Instant::now();
        let img = std::hint::black_box(render());
        times_ms.push(t0.elapsed().as_secs_f64() * 1e3);
        image = Some(img);
    }
    Stats {
        times_ms,
        image: image.unwrap(),
    }
}

fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(|a, b| a.total_cmp(b));
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

fn write_images(
    dir: &PathBuf,
    name: &str,
    image: &voxel::Image,
    z_voxels: u32,
) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let (w, h) = (image.width(), image.height());
    let mut depth = Vec::with_capacity(w * h);
    let mut normal = Vec::with_capacity(3 * w * h);
    for p in image.iter() {
        depth.push(((p.depth as u64 * 255) / z_voxels as u64) as u8);
        normal.extend_from_slice(&if p.depth == 0 { [0; 3] } else { p.to_color() });
    }
    let mut f = std::fs::File::create(dir.join(format!("{name}-depth.pgm")))?;
    write!(f, "P5\n{w} {h}\n255\n")?;
    f.write_all(&depth)?;
    let mut f = std::fs::File::create(dir.join(format!("{name}-normal.ppm")))?;
    write!(f, "P6\n{w} {h}\n255\n")?;
    f.write_all(&normal)
}

/// The depths of image, as --depth-out writes them: width * height
/// little-endian u32 in Fidget's image order (row-major, the top row first).
fn write_depth(dir: &Path, name: &str, image: &voxel::Image) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    let mut bytes = Vec::with_capacity(4 * image.len());
    for p in image.iter() {
        bytes.extend_from_slice(&p.depth.to_le_bytes());
    }
    std::fs::write(dir.join(format!("{name}-depth.bin")), bytes)
}

fn main() {
    let o = parse_args();
    let pool = ThreadPool::Custom(
        rayon::ThreadPoolBuilder::new()
            .num_threads(o.threads)
            .thread_name(|i| format!("fidget-peer-{i}"))
            .build()
            .unwrap_or_else(|e| die(&format!("cannot make a pool of {} threads: {e}", o.threads))),
    );
    assert_eq!(pool.thread_count(), o.threads);

    // Built (and read) before the header and any timing: a bad model prints nothing.
    let jobs: Vec<Job> = match &o.model {
        Some(path) => vec![Job::model(path)],
        None => SURFACES
            .iter()
            .filter(|s| o.surface == "all" || o.surface == s.name)
            .map(Job::surface)
            .collect(),
    };
    println!(
        "# fidget-peer: fidget {FIDGET_VERSION}, {}, {} threads, {}x{}x{} voxels, orthographic depth of a voxel grid{}{}; {}; warmup {} reps {}",
        o.evaluator.name(),
        o.threads,
        o.size,
        o.size,
        o.z_voxels,
        if o.flip_z { " (viewed from below)" } else { "" },
        if o.isotropic {
            " (x and y at one scale)"
        } else {
            ""
        },
        env!("FIDGET_PEER_RUSTC"),
        o.warmup,
        o.reps,
    );

    for s in &jobs {
        // Compiled once per job, outside the timing.
        let (ctx, root) = (&s.ctx, s.root);
        let size = [o.size, o.size, o.z_voxels];
        let cfg = RenderConfig {
            image_size: VoxelSize::new(size[0], size[1], size[2]),
            world_to_model: box_transform(s.lo, s.hi, size, o.flip_z, o.isotropic),
        };
        let stats = match o.evaluator {
            Evaluator::Jit => {
                let shape = JitShape::new(ctx, root)
                    .unwrap_or_else(|e| die(&format!("{}: cannot compile it: {e}", s.name)));
                run_renders(shape, &cfg, &pool, o.warmup, o.reps)
            }
            Evaluator::Vm => {
                let shape = VmShape::new(ctx, root)
                    .unwrap_or_else(|e| die(&format!("{}: cannot compile it: {e}", s.name)));
                run_renders(shape, &cfg, &pool, o.warmup, o.reps)
            }
        };
        let pixels = stats.image.len();
        let hits = stats.image.iter().filter(|p| p.depth != 0).count();
        let saturated = stats.image.iter().filter(|p| p.depth >= o.z_voxels).count();
        let t = &stats.times_ms;
        let min = t.iter().cloned().fold(f64::INFINITY, f64::min);
        let max = t.iter().cloned().fold(0.0, f64::max);
        println!(
            "fidget {} {} size {} z_voxels {} threads {} median_ms {:.2} min_ms {:.2} max_ms {:.2} hits {} pixels {} saturated {}",
            o.evaluator.name(),
            s.name,
            o.size,
            o.z_voxels,
            o.threads,
            median(t),
            min,
            max,
            hits,
            pixels,
            saturated,
        );
        if let Some(dir) = &o.pgm {
            if let Err(e) = write_images(dir, &s.name, &stats.image, o.z_voxels) {
                die(&format!("cannot write images to {}: {e}", dir.display()));
            }
        }
        if let Some(dir) = &o.depth_out {
            if let Err(e) = write_depth(dir, &s.name, &stats.image) {
                die(&format!("cannot write depths to {}: {e}", dir.display()));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    //! The pixel-to-model mapping the README and --help state, checked
    //! against Fidget itself: its matrices, and which point of a voxel its
    //! renderer evaluates (planes between the samples); on cubic grids and
    //! on grids with fewer and more depth levels than pixels a side.
    use super::*;

    const N: u32 = 64;
    const Z_VOXELS: [u32; 3] = [N / 2, N, 4 * N];

    /// The documented model point of voxel (i, j, k) over [lo, hi], with
    /// d depth levels.
    fn documented(
        lo: [f32; 3],
        hi: [f32; 3],
        isotropic: bool,
        d: u32,
        i: u32,
        j: u32,
        k: u32,
    ) -> [f64; 3] {
        let c = |a: usize| 0.5 * (lo[a] as f64 + hi[a] as f64);
        let mut h = [0, 1, 2].map(|a| 0.5 * (hi[a] as f64 - lo[a] as f64));
        if isotropic {
            h[0] = h[0].max(h[1]);
            h[1] = h[0];
        }
        let step = [N, N, d].map(f64::from);
        [
            c(0) - h[0] + i as f64 * 2.0 * h[0] / step[0],
            c(1) + h[1] - (j + 1) as f64 * 2.0 * h[1] / step[1],
            c(2) - h[2] + k as f64 * 2.0 * h[2] / step[2],
        ]
    }

    fn config(lo: [f32; 3], hi: [f32; 3], isotropic: bool, d: u32) -> RenderConfig {
        RenderConfig {
            image_size: VoxelSize::new(N, N, d),
            world_to_model: box_transform(lo, hi, [N, N, d], false, isotropic),
        }
    }

    // The double torus's box: x and y extents differ.
    const LO: [f32; 3] = [-1.1, -1.25, -0.55];
    const HI: [f32; 3] = [1.1, 1.25, 0.55];

    #[test]
    fn matrices_map_voxels_as_documented() {
        for isotropic in [false, true] {
            for d in Z_VOXELS {
                let m = config(LO, HI, isotropic, d).mat();
                for (i, j, k) in [
                    (0, 0, 0),
                    (N - 1, N - 1, d - 1),
                    (N / 2, N / 2, d / 2),
                    (3, 50, 17),
                ] {
                    let p = m.transform_point(&nalgebra::Point3::new(i as f32, j as f32, k as f32));
                    let want = documented(LO, HI, isotropic, d, i, j, k);
                    for a in 0..3 {
                        assert!(
                            (p[a] as f64 - want[a]).abs() < 1e-5,
                            "{isotropic} {d} {i} {j} {k}: {p} {want:?}"
                        );
                    }
                }
            }
        }
    }

    /// Fidget's depths of the plane h = axis - at, which is inside below it.
    fn render_plane(axis: Tree, at: f32, isotropic: bool, d: u32) -> voxel::Image {
        let mut ctx = Context::new();
        let root = ctx.import(&(axis - at));
        let shape = VmShape::new(&ctx, root).unwrap();
        let bound: BoundShape<_, f32> = BoundShape::try_from(shape).unwrap();
        config(LO, HI, isotropic, d).run(bound)
    }

    #[test]
    fn voxels_are_sampled_at_their_corners() {
        // Each plane sits a quarter voxel past sample m: a corner sample
        // counts m inside, a centre sample would not.
        let m = 20u32;
        for isotropic in [false, true] {
            for d in Z_VOXELS {
                let at = |a: usize| {
                    let p = documented(LO, HI, isotropic, d, m, N - 1 - m, m);
                    let q = documented(LO, HI, isotropic, d, m + 1, N - 2 - m, m + 1);
                    (0.75 * p[a] + 0.25 * q[a]) as f32
                };
                let x = render_plane(Tree::x(), at(0), isotropic, d);
                let y = render_plane(Tree::y(), at(1), isotropic, d);
                let z = render_plane(Tree::z(), at(2), isotropic, d);
                for j in 0..N {
                    for i in 0..N {
                        let o = (j * N + i) as usize;
                        // x < at: columns i <= m are inside all the way up (saturated).
                        assert_eq!(
                            x[o].depth,
                            if i <= m { d } else { 0 },
                            "x {isotropic} {d} {i} {j}"
                        );
                        // y < at: rows whose y = lo + (N - 1 - j) dy is sample m or below.
                        assert_eq!(
                            y[o].depth,
                            if N - 1 - j <= m { d } else { 0 },
                            "y {isotropic} {d} {i} {j}"
                        );
                        // z < at: the topmost inside voxel is k = m, depth m + 1.
                        assert_eq!(z[o].depth, m + 1, "z {isotropic} {d} {i} {j}");
                    }
                }
            }
        }
    }
}
