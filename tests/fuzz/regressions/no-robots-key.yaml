map: {width: 4, heigth: 3}
