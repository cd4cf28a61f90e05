# The fuzz targets, one per parser: tests/fuzz/fuzz_<parser>.cpp, seeds from make_seed_corpus.py.
set(USCAL_FUZZ_PARSERS sequence_metafile points_csv lines_csv phantom_json igstk_xml plus_transform
  itk_tfm poses_csv distances_csv text_input)
