//! The embedded database (SQLite, compiled in): wells, imported sources,
//! channels and their samples. Samples are stored per channel in chunks of
//! CHUNK samples (index and values as little-endian f64 blobs, with the
//! chunk's index range), so a long log goes in and comes out at memory
//! speed and a range query reads only the chunks it overlaps.
//!
//! Import is idempotent (a source is known by the SHA-256 of its bytes: the
//! same file twice adds nothing) and atomic (one transaction: an import
//! killed midway leaves the database as it was).
//!
//! The same schema maps onto a server database for a fleet of rigs
//! (`docs/rig-data.md`): the tables as they are, the blobs as `bytea`, the
//! well's name qualified by the rig, one writer per rig.

use crate::log::Log;
use rusqlite::{params, Connection, OptionalExtension};
use sha2::{Digest, Sha256};
use std::path::Path;

/// Samples per stored chunk.
pub const CHUNK: usize = 4096;

/// A database error, with what was being done.
#[derive(Debug, thiserror::Error)]
#[error("{db}: {doing}: {message}")]
pub struct StoreError {
    /// The database file.
    pub db: String,
    /// What was being done.
    pub doing: String,
    /// SQLite's message.
    pub message: String,
}

/// An open database.
pub struct Store {
    conn: Connection,
    name: String,
}

/// What an import did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Imported {
    /// New.
    New {
        /// Its source id.
        source: i64,
        /// Samples (rows) stored.
        samples: usize,
    },
    /// The same bytes were imported before: nothing added.
    AlreadyThere {
        /// The earlier source's id.
        source: i64,
    },
}

const SCHEMA: &str = "
CREATE TABLE IF NOT EXISTS wells (id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE);
CREATE TABLE IF NOT EXISTS sources (
    id INTEGER PRIMARY KEY, well_id INTEGER NOT NULL REFERENCES wells(id),
    path TEXT NOT NULL, sha256 TEXT NOT NULL, samples INTEGER NOT NULL,
    UNIQUE (well_id, sha256));
CREATE TABLE IF NOT EXISTS channels (
    id INTEGER PRIMARY KEY, source_id INTEGER NOT NULL REFERENCES sources(id),
    mnemonic TEXT NOT NULL, unit TEXT NOT NULL, channel TEXT, si_unit TEXT);
CREATE INDEX IF NOT EXISTS channels_by_name ON channels (channel);
CREATE TABLE IF NOT EXISTS chunks (
    channel_id INTEGER NOT NULL REFERENCES channels(id), seq INTEGER NOT NULL,
    index_first REAL NOT NULL, index_last REAL NOT NULL,
    idx BLOB NOT NULL, vals BLOB NOT NULL, PRIMARY KEY (channel_id, seq));
CREATE INDEX IF NOT EXISTS chunks_by_range ON chunks (channel_id, index_first, index_last);
";

fn blob(values: &[f64]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

fn floats(bytes: &[u8]) -> Vec<f64> {
    bytes.chunks_exact(8).map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes"))).collect()
}

/// A closure making a [`StoreError`] of database `db` for what was being done.
fn failure(db: &str) -> impl Fn(&'static str) -> Box<dyn Fn(rusqlite::Error) -> StoreError> + '_ {
    move |doing| {
        let db = db.to_string();
        Box::new(move |e| StoreError { db: db.clone(), doing: doing.into(), message: e.to_string() })
    }
}

/// Stores one channel's `values` against `index` in chunks of CHUNK.
fn insert_chunks(add_chunk: &mut rusqlite::Statement, channel_id: i64, index: &[f64], values: &[f64]) -> rusqlite::Result<()> {
    for (seq, (idx, vals)) in index.chunks(CHUNK).zip(values.chunks(CHUNK)).enumerate() {
        let (first, last) = idx.iter().filter(|v| v.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        add_chunk.execute(params![channel_id, seq as i64, first, last, blob(idx), blob(vals)])?;
    }
    Ok(())
}

/// The (index, value) pairs of chunk rows (idx blob, vals blob).
fn chunk_samples(rows: impl Iterator<Item = rusqlite::Result<(Vec<u8>, Vec<u8>)>>) -> rusqlite::Result<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    for row in rows {
        let (idx, vals) = row?;
        out.extend(floats(&idx).into_iter().zip(floats(&vals)));
    }
    Ok(out)
}

impl Store {
    /// Opens (creating if needed) the database at `path`.
    pub fn open(path: &Path) -> Result<Store, StoreError> {
        let name = path.display().to_string();
        let fail = |doing: &str, e: rusqlite::Error| StoreError { db: name.clone(), doing: doing.into(), message: e.to_string() };
        let conn = Connection::open(path).map_err(|e| fail("open", e))?;
        conn.execute_batch("PRAGMA journal_mode = WAL; PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON;").map_err(|e| fail("configure", e))?;
        conn.execute_batch(SCHEMA).map_err(|e| fail("create the schema", e))?;
        Ok(Store { conn, name })
    }

    fn fail(&self, doing: &str) -> impl Fn(rusqlite::Error) -> StoreError + '_ {
        let doing = doing.to_string();
        move |e| StoreError { db: self.name.clone(), doing: doing.clone(), message: e.to_string() }
    }

    /// Imports `log` read from `bytes` (the file's content, for its
    /// fingerprint) at `path` into well `well`; the first channel is the
    /// index (time s or depth m). One transaction: all or nothing.
    pub fn import(&mut self, well: &str, path: &str, bytes: &[u8], log: &Log) -> Result<Imported, StoreError> {
        let sha = format!("{:x}", Sha256::digest(bytes));
        let fail = failure(&self.name);
        let tx = self.conn.transaction().map_err(fail("begin"))?;
        tx.execute("INSERT OR IGNORE INTO wells (name) VALUES (?1)", params![well]).map_err(fail("add the well"))?;
        let well_id: i64 = tx.query_row("SELECT id FROM wells WHERE name = ?1", params![well], |r| r.get(0)).map_err(fail("find the well"))?;
        if let Some(id) = tx
            .query_row("SELECT id FROM sources WHERE well_id = ?1 AND sha256 = ?2", params![well_id, sha], |r| r.get(0))
            .optional()
            .map_err(fail("look up the source"))?
        {
            return Ok(Imported::AlreadyThere { source: id });
        }
        let samples = log.len();
        tx.execute("INSERT INTO sources (well_id, path, sha256, samples) VALUES (?1, ?2, ?3, ?4)", params![well_id, path, sha, samples as i64])
            .map_err(fail("add the source"))?;
        let source = tx.last_insert_rowid();
        let index = log.channels.first().map(|c| c.values.as_slice()).unwrap_or(&[]);
        {
            let mut add_channel =
                tx.prepare("INSERT INTO channels (source_id, mnemonic, unit, channel, si_unit) VALUES (?1, ?2, ?3, ?4, ?5)").map_err(fail("prepare"))?;
            let mut add_chunk = tx
                .prepare("INSERT INTO chunks (channel_id, seq, index_first, index_last, idx, vals) VALUES (?1, ?2, ?3, ?4, ?5, ?6)")
                .map_err(fail("prepare"))?;
            for c in &log.channels {
                let si = c.unit.map(|u| u.quantity.si_symbol());
                add_channel.execute(params![source, c.mnemonic, c.unit_text, c.channel.map(|ch| ch.name()), si]).map_err(fail("add a channel"))?;
                let channel_id = tx.last_insert_rowid();
                insert_chunks(&mut add_chunk, channel_id, index, &c.values).map_err(fail("add samples"))?;
            }
        }
        tx.commit().map_err(fail("commit"))?;
        Ok(Imported::New { source, samples })
    }

    /// Samples (index, value) of `channel` (a drilling channel name) in
    /// well `well` with the index in [from, to], over every source, sorted
    /// by index (time s or depth m, as each source was indexed).
    pub fn samples(&self, well: &str, channel: &str, from: f64, to: f64) -> Result<Vec<(f64, f64)>, StoreError> {
        self.query_samples(well, channel, None, from, to)
    }

    /// As [`Store::samples`], from time-indexed sources only (index in s:
    /// seconds of the log's own time, or since 1970 UTC for date-time logs).
    pub fn time_samples(&self, well: &str, channel: &str, from: f64, to: f64) -> Result<Vec<(f64, f64)>, StoreError> {
        self.query_samples(well, channel, Some("s"), from, to)
    }

    fn query_samples(&self, well: &str, channel: &str, index_unit: Option<&str>, from: f64, to: f64) -> Result<Vec<(f64, f64)>, StoreError> {
        // A source's index is its first channel.
        let mut q = self
            .conn
            .prepare(
                "SELECT k.idx, k.vals FROM chunks k JOIN channels c ON c.id = k.channel_id JOIN sources s ON s.id = c.source_id \
                 JOIN wells w ON w.id = s.well_id WHERE w.name = ?1 AND c.channel = ?2 AND k.index_last >= ?3 AND k.index_first <= ?4 \
                 AND (?5 IS NULL OR (SELECT i.si_unit FROM channels i WHERE i.source_id = s.id ORDER BY i.id LIMIT 1) = ?5) \
                 ORDER BY k.index_first",
            )
            .map_err(self.fail("query"))?;
        let rows = q
            .query_map(params![well, channel, from, to, index_unit], |r| Ok((r.get::<_, Vec<u8>>(0)?, r.get::<_, Vec<u8>>(1)?)))
            .map_err(self.fail("query"))?;
        let mut out = chunk_samples(rows).map_err(self.fail("read samples"))?;
        out.retain(|(i, _)| *i >= from && *i <= to);
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        Ok(out)
    }

    /// Stores derived channels `columns` (mnemonic, SI unit, values; the
    /// first the time index, s) for `well` under `name` (e.g.
    /// "interpret"), replacing what was stored under that name before; one
    /// transaction. They are a source of path `derived:<name>`, not mapped
    /// to drilling channels.
    pub fn replace_derived(&mut self, well: &str, name: &str, columns: &[(&str, &str, &[f64])]) -> Result<(), StoreError> {
        let fail = failure(&self.name);
        let path = format!("derived:{name}");
        let tx = self.conn.transaction().map_err(fail("begin"))?;
        tx.execute("INSERT OR IGNORE INTO wells (name) VALUES (?1)", params![well]).map_err(fail("add the well"))?;
        let well_id: i64 = tx.query_row("SELECT id FROM wells WHERE name = ?1", params![well], |r| r.get(0)).map_err(fail("find the well"))?;
        tx.execute(
            "DELETE FROM chunks WHERE channel_id IN (SELECT c.id FROM channels c JOIN sources s ON s.id = c.source_id WHERE s.well_id = ?1 AND s.path = ?2)",
            params![well_id, path],
        )
        .map_err(fail("remove the earlier results"))?;
        tx.execute("DELETE FROM channels WHERE source_id IN (SELECT id FROM sources WHERE well_id = ?1 AND path = ?2)", params![well_id, path])
            .map_err(fail("remove the earlier results"))?;
        tx.execute("DELETE FROM sources WHERE well_id = ?1 AND path = ?2", params![well_id, path]).map_err(fail("remove the earlier results"))?;
        let samples = columns.first().map_or(0, |c| c.2.len());
        tx.execute("INSERT INTO sources (well_id, path, sha256, samples) VALUES (?1, ?2, ?3, ?4)", params![well_id, path, path, samples as i64])
            .map_err(fail("add the results"))?;
        let source = tx.last_insert_rowid();
        let index = columns.first().map(|c| c.2).unwrap_or(&[]);
        {
            let mut add_channel =
                tx.prepare("INSERT INTO channels (source_id, mnemonic, unit, channel, si_unit) VALUES (?1, ?2, ?3, NULL, ?3)").map_err(fail("prepare"))?;
            let mut add_chunk = tx
                .prepare("INSERT INTO chunks (channel_id, seq, index_first, index_last, idx, vals) VALUES (?1, ?2, ?3, ?4, ?5, ?6)")
                .map_err(fail("prepare"))?;
            for (mnemonic, unit, values) in columns {
                add_channel.execute(params![source, mnemonic, unit]).map_err(fail("add a channel"))?;
                let channel_id = tx.last_insert_rowid();
                insert_chunks(&mut add_chunk, channel_id, index, values).map_err(fail("add samples"))?;
            }
        }
        tx.commit().map_err(fail("commit"))?;
        Ok(())
    }

    /// Derived channel `mnemonic` stored under `name` for `well`: (time s, value).
    pub fn derived(&self, well: &str, name: &str, mnemonic: &str) -> Result<Vec<(f64, f64)>, StoreError> {
        let mut q = self
            .conn
            .prepare(
                "SELECT k.idx, k.vals FROM chunks k JOIN channels c ON c.id = k.channel_id JOIN sources s ON s.id = c.source_id \
                 JOIN wells w ON w.id = s.well_id WHERE w.name = ?1 AND s.path = ?2 AND c.mnemonic = ?3 ORDER BY k.seq",
            )
            .map_err(self.fail("query"))?;
        let rows = q
            .query_map(params![well, format!("derived:{name}"), mnemonic], |r| Ok((r.get::<_, Vec<u8>>(0)?, r.get::<_, Vec<u8>>(1)?)))
            .map_err(self.fail("query"))?;
        chunk_samples(rows).map_err(self.fail("read samples"))
    }

    /// Number of sources imported for `well`.
    pub fn sources(&self, well: &str) -> Result<usize, StoreError> {
        self.conn
            .query_row("SELECT COUNT(*) FROM sources s JOIN wells w ON w.id = s.well_id WHERE w.name = ?1", params![well], |r| r.get::<_, i64>(0))
            .map(|n| n as usize)
            .map_err(self.fail("count sources"))
    }
}
