// Entry point: styles and the shell.
import './styles.css';
import { Shell } from './app/shell';

const root = document.getElementById('app');
if (root !== null) new Shell(root);
