// Entry point of the Wrightwood web app.
import "./styles.css";
import { App } from "./ui/app";

void new App().start();
