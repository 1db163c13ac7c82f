#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A release's croissant.json read as JSON-LD by rdflib, with no network.

    /usr/bin/python3 tests/release/croissant.py DAVN SOURCE_DIR

Makes a sweep of one 20-second SUMO run and two datasets, releases it, and
reads the bag's croissant.json with rdflib (Debian: python3-rdflib), every
socket refused: the @context is inline, so nothing is fetched. Then holds
the graph against the bag: the dataset conforms to Croissant 1.0 and says
its data are synthetic; each payload file of manifest-sha256.txt is one
FileObject, with the manifest's sha256 (and the file's) and its size; each
field of a record set has a description, and one read from a file names a
FileObject and a JSON path that gives a value for every record; the
features are those of the datasets' /feature. A missing module fails the
test, it never skips.
"""

import hashlib
import json
import pathlib
import re
import socket
import subprocess
import sys
import tempfile

try:
    import h5py
    import rdflib
    from rdflib.namespace import RDF, XSD
except ImportError as e:
    sys.exit(f"FAIL (croissant): {sys.executable} lacks {e.name} (Debian: python3-rdflib, python3-h5py)")

CR = rdflib.Namespace("http://mlcommons.org/croissant/")
RAI = rdflib.Namespace("http://mlcommons.org/croissant/RAI/")
SC = rdflib.Namespace("https://schema.org/")
DCT = rdflib.Namespace("http://purl.org/dc/terms/")

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def run(*args):
    r = subprocess.run(args, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"FAIL (croissant): exit {r.returncode}: {' '.join(map(str, args))}\n{r.stderr}")


def refuse_network(*args, **kwargs):
    raise RuntimeError("croissant.json made the JSON-LD reader open a connection (its @context must be inline)")


def json_path(doc, path):
    """The values a JSON path of the forms croissant.json uses ($, .key,
    ['key'], [*]) selects in `doc`; a key that is absent selects nothing."""
    steps = re.findall(r"\.([A-Za-z_][A-Za-z0-9_]*)|\['([^']*)'\]|\[(\*)\]", path[1:])
    if not path.startswith("$") or "".join(f".{a}" if a else f"['{b}']" if b else "[*]" for a, b, _ in steps) != path[1:]:
        raise ValueError(f"a JSON path croissant.py does not read: {path}")
    values = [doc]
    for key, quoted, star in steps:
        if star:
            values = [x for v in values if isinstance(v, list) for x in v]
        else:
            k = key or quoted
            values = [v[k] for v in values if isinstance(v, dict) and k in v]
    return values


def leaves(graph, field):
    """A field and its sub-fields, depth first."""
    yield field
    for sub in graph.objects(field, CR.subField):
        yield from leaves(graph, sub)


def main():
    davn, src = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    with tempfile.TemporaryDirectory(prefix="davn-croissant.") as tmp:
        tmp = pathlib.Path(tmp)
        (tmp / "s.toml").write_text(
            'name = "t"\n[traffic]\ndensities = [10]\nseeds = [3]\nduration = 20\n'
            f'[replay]\nconfig = "{src}/data/configs/report.toml"\n[replay.grid]\n"uav.range_m" = [400, 450]\n')
        run(davn, "sweep", tmp / "s.toml", "-o", tmp / "out", "-j", "1")
        bag = tmp / "bag"
        run(davn, "release", tmp / "out/index.json", "-o", bag, "--name", "davn-test", "--version", "1.0.0",
            "--date", "2026-12-01")
        text = (bag / "croissant.json").read_text()
        doc = json.loads(text)
        check(isinstance(doc.get("@context"), dict), "the @context is no inline object")

        socket.socket.connect = refuse_network
        socket.create_connection = refuse_network
        g = rdflib.Graph().parse(data=text, format="json-ld", publicID=bag.as_uri() + "/")

        datasets = list(g.subjects(RDF.type, SC.Dataset))
        check(len(datasets) == 1, f"{len(datasets)} sc:Dataset nodes, not 1")
        ds = datasets[0]
        check(str(g.value(ds, DCT.conformsTo)) == "http://mlcommons.org/croissant/1.0",
              "the dataset does not conform to http://mlcommons.org/croissant/1.0")
        check(g.value(ds, RAI.hasSyntheticData) == rdflib.Literal(True, datatype=XSD.boolean),
              "rai:hasSyntheticData is not true")
        for p in ("dataCollection", "dataCollectionType", "dataLimitations", "dataBiases",
                  "personalSensitiveInformation", "dataUseCases", "dataSocialImpact"):
            check(g.value(ds, RAI[p]) is not None, f"rai:{p} is missing")
        check(str(g.value(ds, SC.datePublished)) == "2026-12-01", "datePublished is not the release's --date")

        # One FileObject per payload file, with the manifest's sha256.
        manifest = {}
        for line in (bag / "manifest-sha256.txt").read_text().splitlines():
            digest, path = line.split("  ", 1)
            manifest[path] = digest
        files = {}
        for f in g.subjects(RDF.type, CR.FileObject):
            url = str(g.value(f, SC.contentUrl))
            check(url not in files, f"{url} is two FileObjects")
            files[url] = f
            check((ds, SC.distribution, f) in g, f"{url} is not in the dataset's distribution")
        check(set(files) == set(manifest), "the FileObjects are not the manifest's payload files: "
              f"{sorted(set(files) ^ set(manifest))}")
        for url, f in files.items():
            if url not in manifest:
                continue
            sha = str(g.value(f, SC.sha256))
            check(sha == manifest[url], f"{url}: sha256 {sha}, the manifest says {manifest[url]}")
            check(sha == hashlib.sha256((bag / url).read_bytes()).hexdigest(), f"{url}: sha256 is not the file's")
            check(str(g.value(f, SC.contentSize)) == f"{(bag / url).stat().st_size} B", f"{url}: contentSize")
            check(g.value(f, SC.encodingFormat) is not None, f"{url}: no encodingFormat")
        check(str(g.value(files["data/datasets/d010-s3-range_m400.h5"], SC.encodingFormat)) == "application/x-hdf5",
              "a dataset is not application/x-hdf5")

        # Record sets: every field described, every file-read field giving a value per record.
        record = json.loads((bag / "data/release.json").read_text())
        sets = {str(g.value(s, SC.name)): s for s in g.subjects(RDF.type, CR.RecordSet)}
        check(set(sets) == {"scores", "index", "features"}, f"record sets {sorted(sets)}")
        records = {"scores": len(record["datasets"]), "index": len(record["datasets"])}
        for name, s in sets.items():
            for top in g.objects(s, CR.field):
                for f in leaves(g, top):
                    check(g.value(f, SC.description) is not None, f"{name}: field {f} has no description")
                    source = g.value(f, CR.source)
                    if source is None:
                        continue
                    file = g.value(source, CR.fileObject)
                    path = g.value(g.value(source, CR.extract), CR.jsonPath)
                    check(file in files.values(), f"{name}: field {f} reads {file}, no FileObject")
                    if file not in files.values() or path is None:
                        check(path is not None, f"{name}: field {f} has no jsonPath")
                        continue
                    content = json.loads((bag / str(g.value(file, SC.contentUrl))).read_text())
                    values = json_path(content, str(path))
                    check(len(values) == records.get(name, -1),
                          f"{name}: field {f}: {path} gives {len(values)} values for {records.get(name)} records")
        score_keys = {str(g.value(f, SC.name)) for f in g.objects(sets["scores"], CR.field)}
        check(score_keys == set(record["datasets"][0]["score"]),
              f"the scores' fields are not the score's keys: {sorted(score_keys ^ set(record['datasets'][0]['score']))}")

        # The features, inline, are the datasets' /feature.
        data = json.loads(str(g.value(sets["features"], CR.data)))
        with h5py.File(bag / "data/datasets/d010-s3-range_m400.h5", "r") as h5:
            names = [n.decode() for n in h5["feature"][...]]
        check([d["features/name"] for d in data] == names, "the features are not the dataset's /feature")
        check(all(d["features/unit"] and d["features/description"] for d in data), "a feature lacks unit or description")

    if failures:
        print("FAIL (croissant):\n  " + "\n  ".join(failures), file=sys.stderr)
        sys.exit(1)
    print(f"ok: croissant.json: {len(files)} FileObjects with the manifest's sha256, record sets {sorted(sets)}")


main()
