//! OpenCRG road files through ASAM's C library (`src/fmi2/road_surface.rs`), checked against
//! the files' own numbers read here independently (the text formats' columns, the Belgian
//! block's big-endian floats), the format's border modes by their definitions, and the refusal
//! of unreadable, unknown and damaged files.

use quartercar::fmi2::road_surface::{BorderMode, RoadSurface};
use std::path::{Path, PathBuf};

/// A vendored sample file (ASAM's, Apache 2.0: `vendor/opencrg/samples/LICENSE`).
fn sample(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("vendor/opencrg/samples")
        .join(name)
}

/// A scratch file of this test's own.
fn scratch(name: &str, bytes: &[u8]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("quartercar-road-surface-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

/// The numbers of a text file's data block (LRFI: fields of 10 characters, LDFI: of 20, each
/// row starting in a new 80-character record), in rows of `channels`; a field beginning with
/// `*` is NaN.
fn text_rows(path: &Path, channels: usize, width: usize) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap();
    let block = text.split_once("\n$$$$").unwrap().1;
    let records: Vec<&str> = block.lines().skip(1).collect();
    let records_per_row = channels.div_ceil(80 / width);
    records
        .chunks(records_per_row)
        .map(|row| {
            let mut values = Vec::new();
            for record in row {
                let mut at = 0;
                while at + width <= record.len() && values.len() < channels {
                    let field = &record[at..at + width];
                    values.push(if field.trim_start().starts_with('*') {
                        f64::NAN
                    } else {
                        field
                            .trim()
                            .parse::<f64>()
                            .unwrap_or_else(|_| panic!("{field:?}"))
                    });
                    at += width;
                }
            }
            values
        })
        .collect()
}

/// A row with its NaNs replaced as the library's default (`dCrgGridNaNKeepLast`) does: each
/// takes the nearest valid value to its right (lower `v`), or else to its left.
fn keep_last(row: &[f64]) -> Vec<f64> {
    (0..row.len())
        .map(|j| {
            if !row[j].is_nan() {
                return row[j];
            }
            let right = row[..j].iter().rev().find(|z| !z.is_nan());
            let left = row[j..].iter().find(|z| !z.is_nan());
            *right.or(left).unwrap()
        })
        .collect()
}

#[test]
fn every_sample_opens_with_the_grid_its_header_declares() {
    for (name, u, v, increments) in [
        (
            "handmade_straight.crg",
            (0.0, 22.0),
            (-1.5, 1.5),
            (1.0, 0.5),
        ),
        (
            "handmade_straight_double.crg",
            (0.0, 22.0),
            (-1.5, 1.5),
            (1.0, 0.5),
        ),
        ("handmade_sloped.crg", (0.0, 22.0), (-1.5, 1.5), (1.0, 0.01)),
        ("handmade_banked.crg", (0.0, 22.0), (-1.5, 1.5), (1.0, 0.01)),
        ("handmade_curved.crg", (0.0, 22.0), (-1.5, 1.5), (1.0, 0.01)),
        (
            "handmade_platform.crg",
            (0.0, 22.0),
            (-1.5, 1.5),
            (1.0, 0.01),
        ),
        ("handmade_vtest.crg", (0.0, 22.0), (-1.5, 1.5), (1.0, 0.5)),
        (
            "handmade_straight_minimalist.crg",
            (0.0, 22.0),
            (0.0, 3.0),
            (1.0, 0.5),
        ),
        (
            "belgian_block.crg",
            (730.0, 740.0),
            (-1.7, 1.7),
            (0.01, 0.01),
        ),
    ] {
        let surface = RoadSurface::open(&sample(name)).unwrap_or_else(|e| panic!("{e}"));
        let close =
            |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9;
        assert!(
            close(surface.u_range_m, u),
            "{name}: u {:?}",
            surface.u_range_m
        );
        assert!(
            close(surface.v_range_m, v),
            "{name}: v {:?}",
            surface.v_range_m
        );
        assert!(
            close(surface.increments_m, increments),
            "{name}: {:?}",
            surface.increments_m
        );
    }
}

#[test]
fn heights_at_the_grid_nodes_are_the_text_files_numbers_and_bilinear_between() {
    // Seven long sections at v = -1.5, -1.0, ..., 1.5 m, rows at u = 0, 1, ..., 22 m. LRFI
    // holds single precision, LDFI double; the library keeps its grid in single precision.
    for (name, single) in [
        ("handmade_straight.crg", true),
        ("handmade_straight_double.crg", false),
    ] {
        // Their gaps (`*missing*`) are filled as the library's default says.
        let width = if single { 10 } else { 20 };
        let raw = text_rows(&sample(name), 7, width);
        assert!(raw.iter().flatten().any(|z| z.is_nan()), "{name} has gaps");
        let rows: Vec<Vec<f64>> = raw.iter().map(|row| keep_last(row)).collect();
        assert_eq!(rows.len(), 23, "{name}");
        let surface = RoadSurface::open(&sample(name)).unwrap();
        let node = |i: usize, j: usize| rows[i][j] as f32 as f64;
        for (i, row) in rows.iter().enumerate() {
            for j in 0..row.len() {
                let z = surface.height_m(i as f64, -1.5 + 0.5 * j as f64).unwrap();
                assert_eq!(z, node(i, j), "{name} at row {i}, column {j}");
            }
        }
        // Inside a cell the height is bilinear in u and v.
        for (i, j, a, b) in [(2, 2, 0.25, 0.5), (3, 3, 0.7, 0.1), (5, 1, 0.5, 0.9)] {
            let expected = (1.0 - a) * (1.0 - b) * node(i, j)
                + a * (1.0 - b) * node(i + 1, j)
                + (1.0 - a) * b * node(i, j + 1)
                + a * b * node(i + 1, j + 1);
            let z = surface
                .height_m(i as f64 + a, -1.5 + 0.5 * (j as f64 + b))
                .unwrap();
            assert!((z - expected).abs() < 1e-12, "{name}: {z} vs {expected}");
        }
    }
}

#[test]
fn the_belgian_block_reads_as_its_big_endian_floats() {
    // KRBI: the reference line's heading and 341 long sections from v = -1.7 to 1.7 m at 1 cm,
    // 1001 rows from u = 730 to 740 m at 1 cm, each value an IEEE single, big-endian.
    let path = sample("belgian_block.crg");
    let bytes = std::fs::read(&path).unwrap();
    let separator = bytes.windows(5).position(|w| w == b"\n$$$$").unwrap() + 1;
    let start = separator + bytes[separator..].iter().position(|&b| b == b'\n').unwrap() + 1;
    let sections = |row: usize| -> Vec<f64> {
        (1..342)
            .map(|channel| {
                let at = start + 4 * (row * 342 + channel);
                f32::from_be_bytes(bytes[at..at + 4].try_into().unwrap()) as f64
            })
            .collect()
    };
    let surface = RoadSurface::open(&path).unwrap();
    // The default modifiers move the reference point, where the reference line starts (u = 730
    // m, v = 0: the first row's section 170), to z = 0: every height is the file's less that one.
    let reference_m = keep_last(&sections(0))[170];
    let mut gaps = 0;
    for row in (0..1001).step_by(37) {
        let raw = sections(row);
        gaps += raw.iter().filter(|z| z.is_nan()).count();
        for (section, filled) in keep_last(&raw).iter().enumerate() {
            let (u, v) = (730.0 + 0.01 * row as f64, -1.7 + 0.01 * section as f64);
            let z = surface.height_m(u, v).unwrap();
            // (Single precision at 2 m: 2.4e-7 m.)
            assert!(
                (z - (filled - reference_m)).abs() <= 5e-7,
                "row {row}, section {section}: {z} vs {}",
                filled - reference_m
            );
        }
    }
    // (Its measured block has gaps at the edges, filled as the library's default says.)
    assert!(gaps > 0);
    // What ASAM's library gives through pycrg at v = 0.7 m (the fixture's notes): heights from
    // -71.5 to +32.2 mm, standard deviation 24 mm.
    let heights: Vec<f64> = (0..1001)
        .map(|row| surface.height_m(730.0 + 0.01 * row as f64, 0.7).unwrap())
        .collect();
    let (low, high) = heights
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &z| (l.min(z), h.max(z)));
    let mean = heights.iter().sum::<f64>() / heights.len() as f64;
    let std =
        (heights.iter().map(|z| (z - mean).powi(2)).sum::<f64>() / heights.len() as f64).sqrt();
    assert!(
        (low * 1e3 + 71.5).abs() < 0.05 && (high * 1e3 - 32.2).abs() < 0.05,
        "{low} {high}"
    );
    assert!((std * 1e3 - 24.0).abs() < 0.5, "{std}");
}

#[test]
fn border_modes_extend_the_surface_as_opencrg_defines_them() {
    let mut surface = RoadSurface::open(&sample("handmade_straight.crg")).unwrap();
    let (start, end) = surface.u_range_m;
    let period = end - start;
    for v in [-1.2, 0.0, 0.3] {
        for d in [0.25, 1.5, 4.75] {
            surface.set_border_modes(BorderMode::Zero, BorderMode::Zero);
            assert_eq!(surface.height_m(end + d, v).unwrap(), 0.0);
            assert_eq!(surface.height_m(start - d, v).unwrap(), 0.0);
            surface.set_border_modes(BorderMode::Keep, BorderMode::Keep);
            let (at_end, at_start) = (
                surface.height_m(end, v).unwrap(),
                surface.height_m(start, v).unwrap(),
            );
            assert_eq!(surface.height_m(end + d, v).unwrap(), at_end);
            assert_eq!(surface.height_m(start - d, v).unwrap(), at_start);
            surface.set_border_modes(BorderMode::Repeat, BorderMode::Keep);
            let inside = surface.height_m(start + d, v).unwrap();
            assert!((surface.height_m(end + d, v).unwrap() - inside).abs() < 1e-12);
            assert!((surface.height_m(start + d - period, v).unwrap() - inside).abs() < 1e-12);
            surface.set_border_modes(BorderMode::Reflect, BorderMode::Keep);
            let mirrored = surface.height_m(end - d, v).unwrap();
            assert!((surface.height_m(end + d, v).unwrap() - mirrored).abs() < 1e-12);
        }
    }
    // Across the road: Keep holds the outermost long section.
    surface.set_border_modes(BorderMode::Keep, BorderMode::Keep);
    assert_eq!(
        surface.height_m(3.0, 2.5).unwrap(),
        surface.height_m(3.0, 1.5).unwrap()
    );
}

#[test]
fn files_that_cannot_be_read_or_are_damaged_are_refused_with_their_name_and_why() {
    let missing = Path::new("/nonexistent/road.crg");
    let error = RoadSurface::open(missing).unwrap_err();
    assert!(
        error.contains("/nonexistent/road.crg") && error.contains("cannot read"),
        "{error}"
    );

    let text = std::fs::read_to_string(sample("handmade_straight.crg")).unwrap();
    let unknown = scratch("unknown.crg", text.replace("#:LRFI", "#:LRFX").as_bytes());
    let error = RoadSurface::open(&unknown).unwrap_err();
    assert!(
        error.contains("unknown.crg") && error.contains("#:LRFX is none of"),
        "{error}"
    );

    let intact = std::fs::read(sample("belgian_block.crg")).unwrap();
    // The repository's damaged copy lost 547 bytes of its binary block to a line-ending
    // conversion: every CR LF turned into LF.
    let mut converted = Vec::with_capacity(intact.len());
    let header_end = intact.windows(5).position(|w| w == b"\n$$$$").unwrap();
    converted.extend_from_slice(&intact[..header_end]);
    for (k, &b) in intact[header_end..].iter().enumerate() {
        if !(b == b'\r' && intact.get(header_end + k + 1) == Some(&b'\n')) {
            converted.push(b);
        }
    }
    assert!(converted.len() < intact.len());
    let error = RoadSurface::open(&scratch("converted.crg", &converted)).unwrap_err();
    assert!(
        error.contains("converted.crg") && error.contains("not a whole number of 80-byte records"),
        "{error}"
    );

    // The repository's own damaged copy (crg-bin/belgian_block.crg), which the library reads.
    let damaged = sample("damaged/belgian_block.crg");
    let error = RoadSurface::open(&damaged).unwrap_err();
    assert!(
        error.contains("damaged/belgian_block.crg")
            && error.contains("not a whole number of 80-byte records"),
        "{error}"
    );

    let mut cut = intact.clone();
    cut.truncate(intact.len() - 80);
    let error = RoadSurface::open(&scratch("cut.crg", &cut)).unwrap_err();
    assert!(
        error.contains("fewer than the 342342 of 1001 rows of 342 channels"),
        "{error}"
    );

    let mut unpadded = intact.clone();
    let last = unpadded.len() - 4;
    unpadded[last..].copy_from_slice(&1.0f32.to_be_bytes());
    let error = RoadSurface::open(&scratch("unpadded.crg", &unpadded)).unwrap_err();
    assert!(error.contains("not padded with NaN"), "{error}");

    // A file whose include is missing: the library's own message names the include.
    let error = RoadSurface::open(&sample("testOptionBorderMode.crg")).unwrap_err();
    assert!(
        error.contains("testOptionBorderMode.crg") && error.contains("handmade_sloped_opt.crg"),
        "{error}"
    );
}

/// 200 heights of the surface at `path` along a diagonal across the Belgian block.
fn heights_along_a_diagonal(path: &Path) -> Vec<f64> {
    let surface = RoadSurface::open(path).unwrap();
    (0..200)
        .map(|k| {
            surface
                .height_m(730.0 + 0.047 * k as f64, -1.6 + 0.016 * k as f64)
                .unwrap()
        })
        .collect()
}

#[test]
fn surfaces_read_from_several_threads_at_once_agree_with_one_read_alone() {
    let path = sample("belgian_block.crg");
    let alone = heights_along_a_diagonal(&path);
    let threads: Vec<_> = (0..4)
        .map(|_| {
            let path = path.clone();
            std::thread::spawn(move || heights_along_a_diagonal(&path))
        })
        .collect();
    for thread in threads {
        assert_eq!(thread.join().unwrap(), alone);
    }
}

#[test]
fn a_track_is_the_librarys_surface_along_a_line_of_constant_v() {
    // Every border mode, inside the data and beyond it, on the text files (slope, banking, the
    // platform's modifiers) and the measured block; each piece gives the heights along it.
    let modes = [
        BorderMode::Zero,
        BorderMode::Keep,
        BorderMode::Repeat,
        BorderMode::Reflect,
    ];
    for (name, v_m) in [
        ("handmade_straight.crg", 0.3),
        ("handmade_sloped.crg", -0.7),
        ("handmade_banked.crg", 1.1),
        ("handmade_platform.crg", 0.0),
        ("handmade_curved.crg", -1.4),
        ("belgian_block.crg", 0.7),
    ] {
        let mut surface = RoadSurface::open(&sample(name)).unwrap();
        let (first, last) = surface.u_range_m;
        let length = last - first;
        for mode in modes {
            surface.set_border_modes(mode, BorderMode::Keep);
            let track = surface.track(v_m).unwrap();
            for k in 0..400 {
                let u_m = first - 1.3 * length + 3.7 * length * (k as f64 + 0.37) / 400.0;
                let expected = surface.height_m(u_m, v_m).unwrap();
                let got = track.height_m(u_m);
                assert!(
                    (got - expected).abs() <= 1e-12,
                    "{name} {mode:?} at u = {u_m}: {got} vs {expected}"
                );
                let piece = track.piece_from(u_m);
                let ahead_m = 0.5 * (piece.end_u_m.min(u_m + length) - u_m);
                let along = piece.start_height_m + ahead_m * piece.slope;
                let expected = surface.height_m(u_m + ahead_m, v_m).unwrap();
                assert!(
                    (along - expected).abs() <= 1e-12,
                    "{name} {mode:?} piece from u = {u_m}: {along} vs {expected}"
                );
            }
        }
    }
}

#[test]
fn a_track_beyond_the_road_s_width_is_refused() {
    let surface = RoadSurface::open(&sample("belgian_block.crg")).unwrap();
    let error = surface.track(1.9).unwrap_err();
    assert!(
        error.contains("v = 1.9 m is outside the road's width, -1.7 to 1.7 m"),
        "{error}"
    );
}

#[test]
fn a_track_follows_the_file_s_own_options_and_refuses_smoothing() {
    let text = std::fs::read_to_string(sample("handmade_sloped.crg")).unwrap();
    let with_options = |options: &str| {
        text.replacen(
            "$KD_Definition",
            &format!("$ROAD_CRG_OPTS\n{options}$\n$KD_Definition"),
            1,
        )
    };
    for (file, options) in [
        (
            "repeat_offset.crg",
            "BORDER_MODE_U = 3\nBORDER_OFFSET_U = 0.05\n",
        ),
        (
            "keep_offset.crg",
            "BORDER_MODE_U = 2\nBORDER_OFFSET_U = -0.02\n",
        ),
        ("zero.crg", "BORDER_MODE_U = 1\n"),
    ] {
        let surface = RoadSurface::open(&scratch(file, with_options(options).as_bytes())).unwrap();
        let track = surface.track(0.4).unwrap();
        for k in 0..200 {
            let u_m = -30.0 + 0.37 * k as f64;
            let expected = surface.height_m(u_m, 0.4).unwrap();
            assert!(
                (track.height_m(u_m) - expected).abs() <= 1e-12,
                "{file} at u = {u_m}: {} vs {expected}",
                track.height_m(u_m)
            );
        }
    }
    let smoothed = scratch(
        "smoothed.crg",
        with_options("BORDER_SMOOTH_UBEG = 2.0\n").as_bytes(),
    );
    let error = RoadSurface::open(&smoothed)
        .unwrap()
        .track(0.0)
        .unwrap_err();
    assert!(
        error.contains("blend the heights in and out over 2 m"),
        "{error}"
    );
}
