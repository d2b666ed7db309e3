robot: franka_panda
seed: 0
margin: 0.01
problems:
- {name: table_pick/0001, family: table_pick, scene: table_pick/scene0001.yaml, request: table_pick/request0001.yaml, obstacles: 7}
- {name: table_pick/0002, family: table_pick, scene: table_pick/scene0002.yaml, request: table_pick/request0002.yaml, obstacles: 6}
- {name: table_pick/0003, family: table_pick, scene: table_pick/scene0003.yaml, request: table_pick/request0003.yaml, obstacles: 7}
- {name: table_pick/0004, family: table_pick, scene: table_pick/scene0004.yaml, request: table_pick/request0004.yaml, obstacles: 5}
- {name: table_pick/0005, family: table_pick, scene: table_pick/scene0005.yaml, request: table_pick/request0005.yaml, obstacles: 6}
- {name: table_pick/0006, family: table_pick, scene: table_pick/scene0006.yaml, request: table_pick/request0006.yaml, obstacles: 4}
- {name: table_pick/0007, family: table_pick, scene: table_pick/scene0007.yaml, request: table_pick/request0007.yaml, obstacles: 5}
- {name: table_pick/0008, family: table_pick, scene: table_pick/scene0008.yaml, request: table_pick/request0008.yaml, obstacles: 6}
- {name: table_pick/0009, family: table_pick, scene: table_pick/scene0009.yaml, request: table_pick/request0009.yaml, obstacles: 5}
- {name: table_pick/0010, family: table_pick, scene: table_pick/scene0010.yaml, request: table_pick/request0010.yaml, obstacles: 7}
- {name: table_pick/0011, family: table_pick, scene: table_pick/scene0011.yaml, request: table_pick/request0011.yaml, obstacles: 5}
- {name: table_pick/0012, family: table_pick, scene: table_pick/scene0012.yaml, request: table_pick/request0012.yaml, obstacles: 7}
- {name: table_pick/0013, family: table_pick, scene: table_pick/scene0013.yaml, request: table_pick/request0013.yaml, obstacles: 7}
- {name: table_pick/0014, family: table_pick, scene: table_pick/scene0014.yaml, request: table_pick/request0014.yaml, obstacles: 5}
- {name: table_pick/0015, family: table_pick, scene: table_pick/scene0015.yaml, request: table_pick/request0015.yaml, obstacles: 7}
- {name: table_pick/0016, family: table_pick, scene: table_pick/scene0016.yaml, request: table_pick/request0016.yaml, obstacles: 5}
- {name: table_pick/0017, family: table_pick, scene: table_pick/scene0017.yaml, request: table_pick/request0017.yaml, obstacles: 6}
- {name: table_pick/0018, family: table_pick, scene: table_pick/scene0018.yaml, request: table_pick/request0018.yaml, obstacles: 4}
- {name: table_pick/0019, family: table_pick, scene: table_pick/scene0019.yaml, request: table_pick/request0019.yaml, obstacles: 7}
- {name: table_pick/0020, family: table_pick, scene: table_pick/scene0020.yaml, request: table_pick/request0020.yaml, obstacles: 7}
- {name: table_pick/0021, family: table_pick, scene: table_pick/scene0021.yaml, request: table_pick/request0021.yaml, obstacles: 5}
- {name: table_pick/0022, family: table_pick, scene: table_pick/scene0022.yaml, request: table_pick/request0022.yaml, obstacles: 7}
- {name: table_pick/0023, family: table_pick, scene: table_pick/scene0023.yaml, request: table_pick/request0023.yaml, obstacles: 5}
- {name: table_pick/0024, family: table_pick, scene: table_pick/scene0024.yaml, request: table_pick/request0024.yaml, obstacles: 6}
- {name: table_pick/0025, family: table_pick, scene: table_pick/scene0025.yaml, request: table_pick/request0025.yaml, obstacles: 5}
- {name: table_pick/0026, family: table_pick, scene: table_pick/scene0026.yaml, request: table_pick/request0026.yaml, obstacles: 5}
- {name: table_pick/0027, family: table_pick, scene: table_pick/scene0027.yaml, request: table_pick/request0027.yaml, obstacles: 4}
- {name: table_pick/0028, family: table_pick, scene: table_pick/scene0028.yaml, request: table_pick/request0028.yaml, obstacles: 4}
- {name: table_pick/0029, family: table_pick, scene: table_pick/scene0029.yaml, request: table_pick/request0029.yaml, obstacles: 5}
- {name: table_pick/0030, family: table_pick, scene: table_pick/scene0030.yaml, request: table_pick/request0030.yaml, obstacles: 6}
- {name: table_pick/0031, family: table_pick, scene: table_pick/scene0031.yaml, request: table_pick/request0031.yaml, obstacles: 4}
- {name: table_pick/0032, family: table_pick, scene: table_pick/scene0032.yaml, request: table_pick/request0032.yaml, obstacles: 6}
- {name: table_pick/0033, family: table_pick, scene: table_pick/scene0033.yaml, request: table_pick/request0033.yaml, obstacles: 5}
- {name: table_pick/0034, family: table_pick, scene: table_pick/scene0034.yaml, request: table_pick/request0034.yaml, obstacles: 6}
- {name: table_pick/0035, family: table_pick, scene: table_pick/scene0035.yaml, request: table_pick/request0035.yaml, obstacles: 5}
- {name: table_pick/0036, family: table_pick, scene: table_pick/scene0036.yaml, request: table_pick/request0036.yaml, obstacles: 5}
- {name: table_pick/0037, family: table_pick, scene: table_pick/scene0037.yaml, request: table_pick/request0037.yaml, obstacles: 5}
- {name: table_pick/0038, family: table_pick, scene: table_pick/scene0038.yaml, request: table_pick/request0038.yaml, obstacles: 4}
- {name: table_pick/0039, family: table_pick, scene: table_pick/scene0039.yaml, request: table_pick/request0039.yaml, obstacles: 5}
- {name: table_pick/0040, family: table_pick, scene: table_pick/scene0040.yaml, request: table_pick/request0040.yaml, obstacles: 6}
- {name: shelf/0001, family: shelf, scene: shelf/scene0001.yaml, request: shelf/request0001.yaml, obstacles: 7}
- {name: shelf/0002, family: shelf, scene: shelf/scene0002.yaml, request: shelf/request0002.yaml, obstacles: 7}
- {name: shelf/0003, family: shelf, scene: shelf/scene0003.yaml, request: shelf/request0003.yaml, obstacles: 7}
- {name: shelf/0004, family: shelf, scene: shelf/scene0004.yaml, request: shelf/request0004.yaml, obstacles: 7}
- {name: shelf/0005, family: shelf, scene: shelf/scene0005.yaml, request: shelf/request0005.yaml, obstacles: 7}
- {name: shelf/0006, family: shelf, scene: shelf/scene0006.yaml, request: shelf/request0006.yaml, obstacles: 7}
- {name: shelf/0007, family: shelf, scene: shelf/scene0007.yaml, request: shelf/request0007.yaml, obstacles: 7}
- {name: shelf/0008, family: shelf, scene: shelf/scene0008.yaml, request: shelf/request0008.yaml, obstacles: 7}
- {name: shelf/0009, family: shelf, scene: shelf/scene0009.yaml, request: shelf/request0009.yaml, obstacles: 7}
- {name: shelf/0010, family: shelf, scene: shelf/scene0010.yaml, request: shelf/request0010.yaml, obstacles: 7}
- {name: shelf/0011, family: shelf, scene: shelf/scene0011.yaml, request: shelf/request0011.yaml, obstacles: 7}
- {name: shelf/0012, family: shelf, scene: shelf/scene0012.yaml, request: shelf/request0012.yaml, obstacles: 7}
- {name: shelf/0013, family: shelf, scene: shelf/scene0013.yaml, request: shelf/request0013.yaml, obstacles: 7}
- {name: shelf/0014, family: shelf, scene: shelf/scene0014.yaml, request: shelf/request0014.yaml, obstacles: 7}
- {name: shelf/0015, family: shelf, scene: shelf/scene0015.yaml, request: shelf/request0015.yaml, obstacles: 7}
- {name: shelf/0016, family: shelf, scene: shelf/scene0016.yaml, request: shelf/request0016.yaml, obstacles: 7}
- {name: shelf/0017, family: shelf, scene: shelf/scene0017.yaml, request: shelf/request0017.yaml, obstacles: 7}
- {name: shelf/0018, family: shelf, scene: shelf/scene0018.yaml, request: shelf/request0018.yaml, obstacles: 7}
- {name: shelf/0019, family: shelf, scene: shelf/scene0019.yaml, request: shelf/request0019.yaml, obstacles: 7}
- {name: shelf/0020, family: shelf, scene: shelf/scene0020.yaml, request: shelf/request0020.yaml, obstacles: 7}
- {name: shelf/0021, family: shelf, scene: shelf/scene0021.yaml, request: shelf/request0021.yaml, obstacles: 7}
- {name: shelf/0022, family: shelf, scene: shelf/scene0022.yaml, request: shelf/request0022.yaml, obstacles: 7}
- {name: shelf/0023, family: shelf, scene: shelf/scene0023.yaml, request: shelf/request0023.yaml, obstacles: 7}
- {name: shelf/0024, family: shelf, scene: shelf/scene0024.yaml, request: shelf/request0024.yaml, obstacles: 7}
- {name: shelf/0025, family: shelf, scene: shelf/scene0025.yaml, request: shelf/request0025.yaml, obstacles: 7}
- {name: shelf/0026, family: shelf, scene: shelf/scene0026.yaml, request: shelf/request0026.yaml, obstacles: 7}
- {name: shelf/0027, family: shelf, scene: shelf/scene0027.yaml, request: shelf/request0027.yaml, obstacles: 7}
- {name: shelf/0028, family: shelf, scene: shelf/scene0028.yaml, request: shelf/request0028.yaml, obstacles: 7}
- {name: shelf/0029, family: shelf, scene: shelf/scene0029.yaml, request: shelf/request0029.yaml, obstacles: 7}
- {name: shelf/0030, family: shelf, scene: shelf/scene0030.yaml, request: shelf/request0030.yaml, obstacles: 7}
- {name: shelf/0031, family: shelf, scene: shelf/scene0031.yaml, request: shelf/request0031.yaml, obstacles: 7}
- {name: shelf/0032, family: shelf, scene: shelf/scene0032.yaml, request: shelf/request0032.yaml, obstacles: 7}
- {name: shelf/0033, family: shelf, scene: shelf/scene0033.yaml, request: shelf/request0033.yaml, obstacles: 7}
- {name: shelf/0034, family: shelf, scene: shelf/scene0034.yaml, request: shelf/request0034.yaml, obstacles: 7}
- {name: shelf/0035, family: shelf, scene: shelf/scene0035.yaml, request: shelf/request0035.yaml, obstacles: 7}
- {name: cage/0001, family: cage, scene: cage/scene0001.yaml, request: cage/request0001.yaml, obstacles: 13}
- {name: cage/0002, family: cage, scene: cage/scene0002.yaml, request: cage/request0002.yaml, obstacles: 12}
- {name: cage/0003, family: cage, scene: cage/scene0003.yaml, request: cage/request0003.yaml, obstacles: 13}
- {name: cage/0004, family: cage, scene: cage/scene0004.yaml, request: cage/request0004.yaml, obstacles: 13}
- {name: cage/0005, family: cage, scene: cage/scene0005.yaml, request: cage/request0005.yaml, obstacles: 13}
- {name: cage/0006, family: cage, scene: cage/scene0006.yaml, request: cage/request0006.yaml, obstacles: 12}
- {name: cage/0007, family: cage, scene: cage/scene0007.yaml, request: cage/request0007.yaml, obstacles: 9}
- {name: cage/0008, family: cage, scene: cage/scene0008.yaml, request: cage/request0008.yaml, obstacles: 11}
- {name: cage/0009, family: cage, scene: cage/scene0009.yaml, request: cage/request0009.yaml, obstacles: 9}
- {name: cage/0010, family: cage, scene: cage/scene0010.yaml, request: cage/request0010.yaml, obstacles: 13}
- {name: cage/0011, family: cage, scene: cage/scene0011.yaml, request: cage/request0011.yaml, obstacles: 12}
- {name: cage/0012, family: cage, scene: cage/scene0012.yaml, request: cage/request0012.yaml, obstacles: 13}
- {name: cage/0013, family: cage, scene: cage/scene0013.yaml, request: cage/request0013.yaml, obstacles: 13}
- {name: cage/0014, family: cage, scene: cage/scene0014.yaml, request: cage/request0014.yaml, obstacles: 9}
- {name: cage/0015, family: cage, scene: cage/scene0015.yaml, request: cage/request0015.yaml, obstacles: 9}
- {name: cage/0016, family: cage, scene: cage/scene0016.yaml, request: cage/request0016.yaml, obstacles: 12}
- {name: cage/0017, family: cage, scene: cage/scene0017.yaml, request: cage/request0017.yaml, obstacles: 9}
- {name: cage/0018, family: cage, scene: cage/scene0018.yaml, request: cage/request0018.yaml, obstacles: 12}
- {name: cage/0019, family: cage, scene: cage/scene0019.yaml, request: cage/request0019.yaml, obstacles: 9}
- {name: cage/0020, family: cage, scene: cage/scene0020.yaml, request: cage/request0020.yaml, obstacles: 13}
- {name: cage/0021, family: cage, scene: cage/scene0021.yaml, request: cage/request0021.yaml, obstacles: 12}
- {name: cage/0022, family: cage, scene: cage/scene0022.yaml, request: cage/request0022.yaml, obstacles: 12}
- {name: cage/0023, family: cage, scene: cage/scene0023.yaml, request: cage/request0023.yaml, obstacles: 9}
- {name: cage/0024, family: cage, scene: cage/scene0024.yaml, request: cage/request0024.yaml, obstacles: 12}
- {name: cage/0025, family: cage, scene: cage/scene0025.yaml, request: cage/request0025.yaml, obstacles: 11}
- {name: cage/0026, family: cage, scene: cage/scene0026.yaml, request: cage/request0026.yaml, obstacles: 9}
- {name: cage/0027, family: cage, scene: cage/scene0027.yaml, request: cage/request0027.yaml, obstacles: 9}
- {name: cage/0028, family: cage, scene: cage/scene0028.yaml, request: cage/request0028.yaml, obstacles: 13}
- {name: cage/0029, family: cage, scene: cage/scene0029.yaml, request: cage/request0029.yaml, obstacles: 13}
- {name: cage/0030, family: cage, scene: cage/scene0030.yaml, request: cage/request0030.yaml, obstacles: 9}
- {name: cage/0031, family: cage, scene: cage/scene0031.yaml, request: cage/request0031.yaml, obstacles: 13}
- {name: cage/0032, family: cage, scene: cage/scene0032.yaml, request: cage/request0032.yaml, obstacles: 13}
- {name: cage/0033, family: cage, scene: cage/scene0033.yaml, request: cage/request0033.yaml, obstacles: 13}
- {name: cage/0034, family: cage, scene: cage/scene0034.yaml, request: cage/request0034.yaml, obstacles: 13}
- {name: cage/0035, family: cage, scene: cage/scene0035.yaml, request: cage/request0035.yaml, obstacles: 12}
- {name: box/0001, family: box, scene: box/scene0001.yaml, request: box/request0001.yaml, obstacles: 6}
- {name: box/0002, family: box, scene: box/scene0002.yaml, request: box/request0002.yaml, obstacles: 6}
- {name: box/0003, family: box, scene: box/scene0003.yaml, request: box/request0003.yaml, obstacles: 6}
- {name: box/0004, family: box, scene: box/scene0004.yaml, request: box/request0004.yaml, obstacles: 6}
- {name: box/0005, family: box, scene: box/scene0005.yaml, request: box/request0005.yaml, obstacles: 6}
- {name: box/0006, family: box, scene: box/scene0006.yaml, request: box/request0006.yaml, obstacles: 6}
- {name: box/0007, family: box, scene: box/scene0007.yaml, request: box/request0007.yaml, obstacles: 6}
- {name: box/0008, family: box, scene: box/scene0008.yaml, request: box/request0008.yaml, obstacles: 6}
- {name: box/0009, family: box, scene: box/scene0009.yaml, request: box/request0009.yaml, obstacles: 6}
- {name: box/0010, family: box, scene: box/scene0010.yaml, request: box/request0010.yaml, obstacles: 6}
- {name: box/0011, family: box, scene: box/scene0011.yaml, request: box/request0011.yaml, obstacles: 6}
- {name: box/0012, family: box, scene: box/scene0012.yaml, request: box/request0012.yaml, obstacles: 6}
- {name: box/0013, family: box, scene: box/scene0013.yaml, request: box/request0013.yaml, obstacles: 6}
- {name: box/0014, family: box, scene: box/scene0014.yaml, request: box/request0014.yaml, obstacles: 6}
- {name: box/0015, family: box, scene: box/scene0015.yaml, request: box/request0015.yaml, obstacles: 6}
- {name: box/0016, family: box, scene: box/scene0016.yaml, request: box/request0016.yaml, obstacles: 6}
- {name: box/0017, family: box, scene: box/scene0017.yaml, request: box/request0017.yaml, obstacles: 6}
- {name: box/0018, family: box, scene: box/scene0018.yaml, request: box/request0018.yaml, obstacles: 6}
- {name: box/0019, family: box, scene: box/scene0019.yaml, request: box/request0019.yaml, obstacles: 6}
- {name: box/0020, family: box, scene: box/scene0020.yaml, request: box/request0020.yaml, obstacles: 6}
- {name: box/0021, family: box, scene: box/scene0021.yaml, request: box/request0021.yaml, obstacles: 6}
- {name: box/0022, family: box, scene: box/scene0022.yaml, request: box/request0022.yaml, obstacles: 6}
- {name: box/0023, family: box, scene: box/scene0023.yaml, request: box/request0023.yaml, obstacles: 6}
- {name: box/0024, family: box, scene: box/scene0024.yaml, request: box/request0024.yaml, obstacles: 6}
- {name: box/0025, family: box, scene: box/scene0025.yaml, request: box/request0025.yaml, obstacles: 6}
- {name: table_under_pick/0001, family: table_under_pick, scene: table_under_pick/scene0001.yaml, request: table_under_pick/request0001.yaml,
  obstacles: 6}
- {name: table_under_pick/0002, family: table_under_pick, scene: table_under_pick/scene0002.yaml, request: table_under_pick/request0002.yaml,
  obstacles: 6}
- {name: table_under_pick/0003, family: table_under_pick, scene: table_under_pick/scene0003.yaml, request: table_under_pick/request0003.yaml,
  obstacles: 6}
- {name: table_under_pick/0004, family: table_under_pick, scene: table_under_pick/scene0004.yaml, request: table_under_pick/request0004.yaml,
  obstacles: 6}
- {name: table_under_pick/0005, family: table_under_pick, scene: table_under_pick/scene0005.yaml, request: table_under_pick/request0005.yaml,
  obstacles: 6}
- {name: table_under_pick/0006, family: table_under_pick, scene: table_under_pick/scene0006.yaml, request: table_under_pick/request0006.yaml,
  obstacles: 6}
- {name: table_under_pick/0007, family: table_under_pick, scene: table_under_pick/scene0007.yaml, request: table_under_pick/request0007.yaml,
  obstacles: 6}
- {name: table_under_pick/0008, family: table_under_pick, scene: table_under_pick/scene0008.yaml, request: table_under_pick/request0008.yaml,
  obstacles: 6}
- {name: table_under_pick/0009, family: table_under_pick, scene: table_under_pick/scene0009.yaml, request: table_under_pick/request0009.yaml,
  obstacles: 6}
- {name: table_under_pick/0010, family: table_under_pick, scene: table_under_pick/scene0010.yaml, request: table_under_pick/request0010.yaml,
  obstacles: 6}
- {name: table_under_pick/0011, family: table_under_pick, scene: table_under_pick/scene0011.yaml, request: table_under_pick/request0011.yaml,
  obstacles: 6}
- {name: table_under_pick/0012, family: table_under_pick, scene: table_under_pick/scene0012.yaml, request: table_under_pick/request0012.yaml,
  obstacles: 6}
- {name: table_under_pick/0013, family: table_under_pick, scene: table_under_pick/scene0013.yaml, request: table_under_pick/request0013.yaml,
  obstacles: 6}
- {name: table_under_pick/0014, family: table_under_pick, scene: table_under_pick/scene0014.yaml, request: table_under_pick/request0014.yaml,
  obstacles: 6}
- {name: table_under_pick/0015, family: table_under_pick, scene: table_under_pick/scene0015.yaml, request: table_under_pick/request0015.yaml,
  obstacles: 6}
- {name: table_under_pick/0016, family: table_under_pick, scene: table_under_pick/scene0016.yaml, request: table_under_pick/request0016.yaml,
  obstacles: 6}
- {name: table_under_pick/0017, family: table_under_pick, scene: table_under_pick/scene0017.yaml, request: table_under_pick/request0017.yaml,
  obstacles: 6}
- {name: table_under_pick/0018, family: table_under_pick, scene: table_under_pick/scene0018.yaml, request: table_under_pick/request0018.yaml,
  obstacles: 6}
- {name: table_under_pick/0019, family: table_under_pick, scene: table_under_pick/scene0019.yaml, request: table_under_pick/request0019.yaml,
  obstacles: 6}
- {name: table_under_pick/0020, family: table_under_pick, scene: table_under_pick/scene0020.yaml, request: table_under_pick/request0020.yaml,
  obstacles: 6}
- {name: table_under_pick/0021, family: table_under_pick, scene: table_under_pick/scene0021.yaml, request: table_under_pick/request0021.yaml,
  obstacles: 6}
- {name: table_under_pick/0022, family: table_under_pick, scene: table_under_pick/scene0022.yaml, request: table_under_pick/request0022.yaml,
  obstacles: 6}
- {name: table_under_pick/0023, family: table_under_pick, scene: table_under_pick/scene0023.yaml, request: table_under_pick/request0023.yaml,
  obstacles: 6}
- {name: table_under_pick/0024, family: table_under_pick, scene: table_under_pick/scene0024.yaml, request: table_under_pick/request0024.yaml,
  obstacles: 6}
- {name: table_under_pick/0025, family: table_under_pick, scene: table_under_pick/scene0025.yaml, request: table_under_pick/request0025.yaml,
  obstacles: 6}
- {name: bookshelf_tall/0001, family: bookshelf_tall, scene: bookshelf_tall/scene0001.yaml, request: bookshelf_tall/request0001.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0002, family: bookshelf_tall, scene: bookshelf_tall/scene0002.yaml, request: bookshelf_tall/request0002.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0003, family: bookshelf_tall, scene: bookshelf_tall/scene0003.yaml, request: bookshelf_tall/request0003.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0004, family: bookshelf_tall, scene: bookshelf_tall/scene0004.yaml, request: bookshelf_tall/request0004.yaml,
  obstacles: 9}
- {name: bookshelf_tall/0005, family: bookshelf_tall, scene: bookshelf_tall/scene0005.yaml, request: bookshelf_tall/request0005.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0006, family: bookshelf_tall, scene: bookshelf_tall/scene0006.yaml, request: bookshelf_tall/request0006.yaml,
  obstacles: 9}
- {name: bookshelf_tall/0007, family: bookshelf_tall, scene: bookshelf_tall/scene0007.yaml, request: bookshelf_tall/request0007.yaml,
  obstacles: 9}
- {name: bookshelf_tall/0008, family: bookshelf_tall, scene: bookshelf_tall/scene0008.yaml, request: bookshelf_tall/request0008.yaml,
  obstacles: 9}
- {name: bookshelf_tall/0009, family: bookshelf_tall, scene: bookshelf_tall/scene0009.yaml, request: bookshelf_tall/request0009.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0010, family: bookshelf_tall, scene: bookshelf_tall/scene0010.yaml, request: bookshelf_tall/request0010.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0011, family: bookshelf_tall, scene: bookshelf_tall/scene0011.yaml, request: bookshelf_tall/request0011.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0012, family: bookshelf_tall, scene: bookshelf_tall/scene0012.yaml, request: bookshelf_tall/request0012.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0013, family: bookshelf_tall, scene: bookshelf_tall/scene0013.yaml, request: bookshelf_tall/request0013.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0014, family: bookshelf_tall, scene: bookshelf_tall/scene0014.yaml, request: bookshelf_tall/request0014.yaml,
  obstacles: 9}
- {name: bookshelf_tall/0015, family: bookshelf_tall, scene: bookshelf_tall/scene0015.yaml, request: bookshelf_tall/request0015.yaml,
  obstacles: 9}
- {name: bookshelf_tall/0016, family: bookshelf_tall, scene: bookshelf_tall/scene0016.yaml, request: bookshelf_tall/request0016.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0017, family: bookshelf_tall, scene: bookshelf_tall/scene0017.yaml, request: bookshelf_tall/request0017.yaml,
  obstacles: 9}
- {name: bookshelf_tall/0018, family: bookshelf_tall, scene: bookshelf_tall/scene0018.yaml, request: bookshelf_tall/request0018.yaml,
  obstacles: 9}
- {name: bookshelf_tall/0019, family: bookshelf_tall, scene: bookshelf_tall/scene0019.yaml, request: bookshelf_tall/request0019.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0020, family: bookshelf_tall, scene: bookshelf_tall/scene0020.yaml, request: bookshelf_tall/request0020.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0021, family: bookshelf_tall, scene: bookshelf_tall/scene0021.yaml, request: bookshelf_tall/request0021.yaml,
  obstacles: 9}
- {name: bookshelf_tall/0022, family: bookshelf_tall, scene: bookshelf_tall/scene0022.yaml, request: bookshelf_tall/request0022.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0023, family: bookshelf_tall, scene: bookshelf_tall/scene0023.yaml, request: bookshelf_tall/request0023.yaml,
  obstacles: 9}
- {name: bookshelf_tall/0024, family: bookshelf_tall, scene: bookshelf_tall/scene0024.yaml, request: bookshelf_tall/request0024.yaml,
  obstacles: 10}
- {name: bookshelf_tall/0025, family: bookshelf_tall, scene: bookshelf_tall/scene0025.yaml, request: bookshelf_tall/request0025.yaml,
  obstacles: 9}
