//! The readers never panic: random bytes, and random mutations of a valid
//! LAS file (lines dropped, doubled, truncated, characters changed).

use proptest::prelude::*;
use rigdata::{las, ChannelMap, Log};

const VALID: &str = "~V\nVERS. 2.0 : v\nWRAP. YES : w\n~W\nNULL. -999.25 : n\nSTRT.s 0 : s\n~C\nTIME.s : t\nHKLD.klbf : h\nTQA.kN.m : q\nRPMA.rpm : r\n~P\nMW.ppg 10 : mud\n~A\n0\n1 2 3\n1 -999.25 2\n3 4 5\n";

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn random_text_never_panics(text in "\\PC{0,400}") {
        if let Ok(file) = las::read(&text, "fuzz") {
            let _ = Log::from_las(&file, &ChannelMap::new(), "fuzz");
        }
    }

    #[test]
    fn mutated_files_never_panic(ops in proptest::collection::vec((0usize..4, 0usize..40, any::<char>()), 0..12)) {
        let mut lines: Vec<String> = VALID.lines().map(String::from).collect();
        for (op, at, c) in ops {
            if lines.is_empty() { break; }
            let i = at % lines.len();
            match op {
                0 => { lines.remove(i); }
                1 => { let l = lines[i].clone(); lines.insert(i, l); }
                2 => { let cut = lines[i].chars().count() / 2; lines[i] = lines[i].chars().take(cut).collect(); }
                _ => { let mut chars: Vec<char> = lines[i].chars().collect(); if !chars.is_empty() { let k = at % chars.len(); chars[k] = c; } lines[i] = chars.into_iter().collect(); }
            }
        }
        let text = lines.join("\n");
        if let Ok(file) = las::read(&text, "fuzz") {
            let _ = Log::from_las(&file, &ChannelMap::new(), "fuzz");
            let _ = las::read(&las::write(&file), "again");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1000, ..ProptestConfig::default() })]

    #[test]
    fn random_witsml_never_panics(cut in 0usize..900, c in any::<char>(), at in 0usize..900) {
        let good = "<trajectoryStation><md uom=\"m\">10</md><incl uom=\"rad\">0.1</incl><azi uom=\"dega\">30</azi></trajectoryStation><tubular uid=\"t\"><name>T</name><tubularComponent><typeTubularComp>drill pipe</typeTubularComp><sequence>1</sequence><od uom=\"in\">5</od><len uom=\"m\">9</len></tubularComponent></tubular><wbGeometrySection><typeHoleCasing>casing</typeHoleCasing><mdTop uom=\"m\">0</mdTop><mdBottom uom=\"m\">9</mdBottom><idSection uom=\"m\">0.2</idSection></wbGeometrySection><logs><log><name>L</name><indexType>date time</indexType><nullValue>-999.25</nullValue><logCurveInfo><mnemonic>HKLD</mnemonic><unit>N</unit></logCurveInfo><logData><mnemonicList>Time,HKLD</mnemonicList><unitList>unitless,N</unitList><data>2016-07-01T00:00:00Z,1</data><data>2016-07-01T00:00:01Z,-999.25</data></logData></log></logs>";
        let mut chars: Vec<char> = good.chars().collect();
        let k = at % chars.len();
        chars[k] = c;
        chars.truncate(cut.max(1).min(chars.len()));
        let text: String = chars.into_iter().collect();
        let _ = rigdata::witsml::read_trajectory(&text, "fuzz");
        let _ = rigdata::witsml::read_tubulars(&text, "fuzz");
        let _ = rigdata::witsml::read_geometry(&text, "fuzz");
        if let Ok(logs) = rigdata::witsml::read_logs(&text, "fuzz") {
            for log in &logs {
                let _ = Log::from_witsml(log, &ChannelMap::new(), "fuzz");
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn random_csv_never_panics(text in "[-0-9a-zA-Z.,:\\[\\]() \n\"TZ]{0,300}") {
        if let Ok(columns) = rigdata::csv_log::read(&text, "fuzz") {
            let _ = Log::from_csv(&columns, &ChannelMap::new(), "fuzz");
        }
    }
}
